//! Channels that come one per blade or one per strain gage, as arrays in the order CalcOuts
//! fills them: `TipDxc[k]` is blade k+1's `TipDxc`, `SpnMLxb[k][g]` blade k+1's gage g+1,
//! `TwHtMLxt[g]` tower gage g+1. The compiler checks every name against the catalogue.

#![allow(non_upper_case_globals)]

use super::Channel as Ch;

pub const PtchPMzc: [Ch; 3] = [Ch::PtchPMzc1, Ch::PtchPMzc2, Ch::PtchPMzc3];
pub const QD2_BT: [Ch; 3] = [Ch::QD2_BT1, Ch::QD2_BT2, Ch::QD2_BT3];
pub const QD_BT: [Ch; 3] = [Ch::QD_BT1, Ch::QD_BT2, Ch::QD_BT3];
pub const Q_BT: [Ch; 3] = [Ch::Q_BT1, Ch::Q_BT2, Ch::Q_BT3];
pub const RootFxb: [Ch; 3] = [Ch::RootFxb1, Ch::RootFxb2, Ch::RootFxb3];
pub const RootFxc: [Ch; 3] = [Ch::RootFxc1, Ch::RootFxc2, Ch::RootFxc3];
pub const RootFyb: [Ch; 3] = [Ch::RootFyb1, Ch::RootFyb2, Ch::RootFyb3];
pub const RootFyc: [Ch; 3] = [Ch::RootFyc1, Ch::RootFyc2, Ch::RootFyc3];
pub const RootFzc: [Ch; 3] = [Ch::RootFzc1, Ch::RootFzc2, Ch::RootFzc3];
pub const RootMxb: [Ch; 3] = [Ch::RootMxb1, Ch::RootMxb2, Ch::RootMxb3];
pub const RootMxc: [Ch; 3] = [Ch::RootMxc1, Ch::RootMxc2, Ch::RootMxc3];
pub const RootMyb: [Ch; 3] = [Ch::RootMyb1, Ch::RootMyb2, Ch::RootMyb3];
pub const RootMyc: [Ch; 3] = [Ch::RootMyc1, Ch::RootMyc2, Ch::RootMyc3];
pub const RootMzc: [Ch; 3] = [Ch::RootMzc1, Ch::RootMzc2, Ch::RootMzc3];
pub const TipALxb: [Ch; 3] = [Ch::TipALxb1, Ch::TipALxb2, Ch::TipALxb3];
pub const TipALyb: [Ch; 3] = [Ch::TipALyb1, Ch::TipALyb2, Ch::TipALyb3];
pub const TipALzb: [Ch; 3] = [Ch::TipALzb1, Ch::TipALzb2, Ch::TipALzb3];
pub const TipClrnc: [Ch; 3] = [Ch::TipClrnc1, Ch::TipClrnc2, Ch::TipClrnc3];
pub const TipDxb: [Ch; 3] = [Ch::TipDxb1, Ch::TipDxb2, Ch::TipDxb3];
pub const TipDxc: [Ch; 3] = [Ch::TipDxc1, Ch::TipDxc2, Ch::TipDxc3];
pub const TipDyb: [Ch; 3] = [Ch::TipDyb1, Ch::TipDyb2, Ch::TipDyb3];
pub const TipDyc: [Ch; 3] = [Ch::TipDyc1, Ch::TipDyc2, Ch::TipDyc3];
pub const TipDzc: [Ch; 3] = [Ch::TipDzc1, Ch::TipDzc2, Ch::TipDzc3];
pub const TipRDxb: [Ch; 3] = [Ch::TipRDxb1, Ch::TipRDxb2, Ch::TipRDxb3];
pub const TipRDyb: [Ch; 3] = [Ch::TipRDyb1, Ch::TipRDyb2, Ch::TipRDyb3];
pub const TipRDzc: [Ch; 3] = [Ch::TipRDzc1, Ch::TipRDzc2, Ch::TipRDzc3];
pub const SpnALxb: [[Ch; 9]; 3] = [
    [Ch::Spn1ALxb1, Ch::Spn2ALxb1, Ch::Spn3ALxb1, Ch::Spn4ALxb1, Ch::Spn5ALxb1, Ch::Spn6ALxb1, Ch::Spn7ALxb1, Ch::Spn8ALxb1, Ch::Spn9ALxb1],
    [Ch::Spn1ALxb2, Ch::Spn2ALxb2, Ch::Spn3ALxb2, Ch::Spn4ALxb2, Ch::Spn5ALxb2, Ch::Spn6ALxb2, Ch::Spn7ALxb2, Ch::Spn8ALxb2, Ch::Spn9ALxb2],
    [Ch::Spn1ALxb3, Ch::Spn2ALxb3, Ch::Spn3ALxb3, Ch::Spn4ALxb3, Ch::Spn5ALxb3, Ch::Spn6ALxb3, Ch::Spn7ALxb3, Ch::Spn8ALxb3, Ch::Spn9ALxb3],
];
pub const SpnALyb: [[Ch; 9]; 3] = [
    [Ch::Spn1ALyb1, Ch::Spn2ALyb1, Ch::Spn3ALyb1, Ch::Spn4ALyb1, Ch::Spn5ALyb1, Ch::Spn6ALyb1, Ch::Spn7ALyb1, Ch::Spn8ALyb1, Ch::Spn9ALyb1],
    [Ch::Spn1ALyb2, Ch::Spn2ALyb2, Ch::Spn3ALyb2, Ch::Spn4ALyb2, Ch::Spn5ALyb2, Ch::Spn6ALyb2, Ch::Spn7ALyb2, Ch::Spn8ALyb2, Ch::Spn9ALyb2],
    [Ch::Spn1ALyb3, Ch::Spn2ALyb3, Ch::Spn3ALyb3, Ch::Spn4ALyb3, Ch::Spn5ALyb3, Ch::Spn6ALyb3, Ch::Spn7ALyb3, Ch::Spn8ALyb3, Ch::Spn9ALyb3],
];
pub const SpnALzb: [[Ch; 9]; 3] = [
    [Ch::Spn1ALzb1, Ch::Spn2ALzb1, Ch::Spn3ALzb1, Ch::Spn4ALzb1, Ch::Spn5ALzb1, Ch::Spn6ALzb1, Ch::Spn7ALzb1, Ch::Spn8ALzb1, Ch::Spn9ALzb1],
    [Ch::Spn1ALzb2, Ch::Spn2ALzb2, Ch::Spn3ALzb2, Ch::Spn4ALzb2, Ch::Spn5ALzb2, Ch::Spn6ALzb2, Ch::Spn7ALzb2, Ch::Spn8ALzb2, Ch::Spn9ALzb2],
    [Ch::Spn1ALzb3, Ch::Spn2ALzb3, Ch::Spn3ALzb3, Ch::Spn4ALzb3, Ch::Spn5ALzb3, Ch::Spn6ALzb3, Ch::Spn7ALzb3, Ch::Spn8ALzb3, Ch::Spn9ALzb3],
];
pub const SpnMLxb: [[Ch; 9]; 3] = [
    [Ch::Spn1MLxb1, Ch::Spn2MLxb1, Ch::Spn3MLxb1, Ch::Spn4MLxb1, Ch::Spn5MLxb1, Ch::Spn6MLxb1, Ch::Spn7MLxb1, Ch::Spn8MLxb1, Ch::Spn9MLxb1],
    [Ch::Spn1MLxb2, Ch::Spn2MLxb2, Ch::Spn3MLxb2, Ch::Spn4MLxb2, Ch::Spn5MLxb2, Ch::Spn6MLxb2, Ch::Spn7MLxb2, Ch::Spn8MLxb2, Ch::Spn9MLxb2],
    [Ch::Spn1MLxb3, Ch::Spn2MLxb3, Ch::Spn3MLxb3, Ch::Spn4MLxb3, Ch::Spn5MLxb3, Ch::Spn6MLxb3, Ch::Spn7MLxb3, Ch::Spn8MLxb3, Ch::Spn9MLxb3],
];
pub const SpnMLyb: [[Ch; 9]; 3] = [
    [Ch::Spn1MLyb1, Ch::Spn2MLyb1, Ch::Spn3MLyb1, Ch::Spn4MLyb1, Ch::Spn5MLyb1, Ch::Spn6MLyb1, Ch::Spn7MLyb1, Ch::Spn8MLyb1, Ch::Spn9MLyb1],
    [Ch::Spn1MLyb2, Ch::Spn2MLyb2, Ch::Spn3MLyb2, Ch::Spn4MLyb2, Ch::Spn5MLyb2, Ch::Spn6MLyb2, Ch::Spn7MLyb2, Ch::Spn8MLyb2, Ch::Spn9MLyb2],
    [Ch::Spn1MLyb3, Ch::Spn2MLyb3, Ch::Spn3MLyb3, Ch::Spn4MLyb3, Ch::Spn5MLyb3, Ch::Spn6MLyb3, Ch::Spn7MLyb3, Ch::Spn8MLyb3, Ch::Spn9MLyb3],
];
pub const SpnMLzb: [[Ch; 9]; 3] = [
    [Ch::Spn1MLzb1, Ch::Spn2MLzb1, Ch::Spn3MLzb1, Ch::Spn4MLzb1, Ch::Spn5MLzb1, Ch::Spn6MLzb1, Ch::Spn7MLzb1, Ch::Spn8MLzb1, Ch::Spn9MLzb1],
    [Ch::Spn1MLzb2, Ch::Spn2MLzb2, Ch::Spn3MLzb2, Ch::Spn4MLzb2, Ch::Spn5MLzb2, Ch::Spn6MLzb2, Ch::Spn7MLzb2, Ch::Spn8MLzb2, Ch::Spn9MLzb2],
    [Ch::Spn1MLzb3, Ch::Spn2MLzb3, Ch::Spn3MLzb3, Ch::Spn4MLzb3, Ch::Spn5MLzb3, Ch::Spn6MLzb3, Ch::Spn7MLzb3, Ch::Spn8MLzb3, Ch::Spn9MLzb3],
];
pub const TwHtALxt: [Ch; 9] = [Ch::TwHt1ALxt, Ch::TwHt2ALxt, Ch::TwHt3ALxt, Ch::TwHt4ALxt, Ch::TwHt5ALxt, Ch::TwHt6ALxt, Ch::TwHt7ALxt, Ch::TwHt8ALxt, Ch::TwHt9ALxt];
pub const TwHtALyt: [Ch; 9] = [Ch::TwHt1ALyt, Ch::TwHt2ALyt, Ch::TwHt3ALyt, Ch::TwHt4ALyt, Ch::TwHt5ALyt, Ch::TwHt6ALyt, Ch::TwHt7ALyt, Ch::TwHt8ALyt, Ch::TwHt9ALyt];
pub const TwHtALzt: [Ch; 9] = [Ch::TwHt1ALzt, Ch::TwHt2ALzt, Ch::TwHt3ALzt, Ch::TwHt4ALzt, Ch::TwHt5ALzt, Ch::TwHt6ALzt, Ch::TwHt7ALzt, Ch::TwHt8ALzt, Ch::TwHt9ALzt];
pub const TwHtMLxt: [Ch; 9] = [Ch::TwHt1MLxt, Ch::TwHt2MLxt, Ch::TwHt3MLxt, Ch::TwHt4MLxt, Ch::TwHt5MLxt, Ch::TwHt6MLxt, Ch::TwHt7MLxt, Ch::TwHt8MLxt, Ch::TwHt9MLxt];
pub const TwHtMLyt: [Ch; 9] = [Ch::TwHt1MLyt, Ch::TwHt2MLyt, Ch::TwHt3MLyt, Ch::TwHt4MLyt, Ch::TwHt5MLyt, Ch::TwHt6MLyt, Ch::TwHt7MLyt, Ch::TwHt8MLyt, Ch::TwHt9MLyt];
pub const TwHtMLzt: [Ch; 9] = [Ch::TwHt1MLzt, Ch::TwHt2MLzt, Ch::TwHt3MLzt, Ch::TwHt4MLzt, Ch::TwHt5MLzt, Ch::TwHt6MLzt, Ch::TwHt7MLzt, Ch::TwHt8MLzt, Ch::TwHt9MLzt];
pub const SpnFLxb: [[Ch; 9]; 3] = [
    [Ch::Spn1FLxb1, Ch::Spn2FLxb1, Ch::Spn3FLxb1, Ch::Spn4FLxb1, Ch::Spn5FLxb1, Ch::Spn6FLxb1, Ch::Spn7FLxb1, Ch::Spn8FLxb1, Ch::Spn9FLxb1],
    [Ch::Spn1FLxb2, Ch::Spn2FLxb2, Ch::Spn3FLxb2, Ch::Spn4FLxb2, Ch::Spn5FLxb2, Ch::Spn6FLxb2, Ch::Spn7FLxb2, Ch::Spn8FLxb2, Ch::Spn9FLxb2],
    [Ch::Spn1FLxb3, Ch::Spn2FLxb3, Ch::Spn3FLxb3, Ch::Spn4FLxb3, Ch::Spn5FLxb3, Ch::Spn6FLxb3, Ch::Spn7FLxb3, Ch::Spn8FLxb3, Ch::Spn9FLxb3],
];
pub const SpnFLyb: [[Ch; 9]; 3] = [
    [Ch::Spn1FLyb1, Ch::Spn2FLyb1, Ch::Spn3FLyb1, Ch::Spn4FLyb1, Ch::Spn5FLyb1, Ch::Spn6FLyb1, Ch::Spn7FLyb1, Ch::Spn8FLyb1, Ch::Spn9FLyb1],
    [Ch::Spn1FLyb2, Ch::Spn2FLyb2, Ch::Spn3FLyb2, Ch::Spn4FLyb2, Ch::Spn5FLyb2, Ch::Spn6FLyb2, Ch::Spn7FLyb2, Ch::Spn8FLyb2, Ch::Spn9FLyb2],
    [Ch::Spn1FLyb3, Ch::Spn2FLyb3, Ch::Spn3FLyb3, Ch::Spn4FLyb3, Ch::Spn5FLyb3, Ch::Spn6FLyb3, Ch::Spn7FLyb3, Ch::Spn8FLyb3, Ch::Spn9FLyb3],
];
pub const SpnFLzb: [[Ch; 9]; 3] = [
    [Ch::Spn1FLzb1, Ch::Spn2FLzb1, Ch::Spn3FLzb1, Ch::Spn4FLzb1, Ch::Spn5FLzb1, Ch::Spn6FLzb1, Ch::Spn7FLzb1, Ch::Spn8FLzb1, Ch::Spn9FLzb1],
    [Ch::Spn1FLzb2, Ch::Spn2FLzb2, Ch::Spn3FLzb2, Ch::Spn4FLzb2, Ch::Spn5FLzb2, Ch::Spn6FLzb2, Ch::Spn7FLzb2, Ch::Spn8FLzb2, Ch::Spn9FLzb2],
    [Ch::Spn1FLzb3, Ch::Spn2FLzb3, Ch::Spn3FLzb3, Ch::Spn4FLzb3, Ch::Spn5FLzb3, Ch::Spn6FLzb3, Ch::Spn7FLzb3, Ch::Spn8FLzb3, Ch::Spn9FLzb3],
];
pub const SpnTDxb: [[Ch; 9]; 3] = [
    [Ch::Spn1TDxb1, Ch::Spn2TDxb1, Ch::Spn3TDxb1, Ch::Spn4TDxb1, Ch::Spn5TDxb1, Ch::Spn6TDxb1, Ch::Spn7TDxb1, Ch::Spn8TDxb1, Ch::Spn9TDxb1],
    [Ch::Spn1TDxb2, Ch::Spn2TDxb2, Ch::Spn3TDxb2, Ch::Spn4TDxb2, Ch::Spn5TDxb2, Ch::Spn6TDxb2, Ch::Spn7TDxb2, Ch::Spn8TDxb2, Ch::Spn9TDxb2],
    [Ch::Spn1TDxb3, Ch::Spn2TDxb3, Ch::Spn3TDxb3, Ch::Spn4TDxb3, Ch::Spn5TDxb3, Ch::Spn6TDxb3, Ch::Spn7TDxb3, Ch::Spn8TDxb3, Ch::Spn9TDxb3],
];
pub const SpnTDyb: [[Ch; 9]; 3] = [
    [Ch::Spn1TDyb1, Ch::Spn2TDyb1, Ch::Spn3TDyb1, Ch::Spn4TDyb1, Ch::Spn5TDyb1, Ch::Spn6TDyb1, Ch::Spn7TDyb1, Ch::Spn8TDyb1, Ch::Spn9TDyb1],
    [Ch::Spn1TDyb2, Ch::Spn2TDyb2, Ch::Spn3TDyb2, Ch::Spn4TDyb2, Ch::Spn5TDyb2, Ch::Spn6TDyb2, Ch::Spn7TDyb2, Ch::Spn8TDyb2, Ch::Spn9TDyb2],
    [Ch::Spn1TDyb3, Ch::Spn2TDyb3, Ch::Spn3TDyb3, Ch::Spn4TDyb3, Ch::Spn5TDyb3, Ch::Spn6TDyb3, Ch::Spn7TDyb3, Ch::Spn8TDyb3, Ch::Spn9TDyb3],
];
pub const SpnTDzb: [[Ch; 9]; 3] = [
    [Ch::Spn1TDzb1, Ch::Spn2TDzb1, Ch::Spn3TDzb1, Ch::Spn4TDzb1, Ch::Spn5TDzb1, Ch::Spn6TDzb1, Ch::Spn7TDzb1, Ch::Spn8TDzb1, Ch::Spn9TDzb1],
    [Ch::Spn1TDzb2, Ch::Spn2TDzb2, Ch::Spn3TDzb2, Ch::Spn4TDzb2, Ch::Spn5TDzb2, Ch::Spn6TDzb2, Ch::Spn7TDzb2, Ch::Spn8TDzb2, Ch::Spn9TDzb2],
    [Ch::Spn1TDzb3, Ch::Spn2TDzb3, Ch::Spn3TDzb3, Ch::Spn4TDzb3, Ch::Spn5TDzb3, Ch::Spn6TDzb3, Ch::Spn7TDzb3, Ch::Spn8TDzb3, Ch::Spn9TDzb3],
];
pub const SpnRDxb: [[Ch; 9]; 3] = [
    [Ch::Spn1RDxb1, Ch::Spn2RDxb1, Ch::Spn3RDxb1, Ch::Spn4RDxb1, Ch::Spn5RDxb1, Ch::Spn6RDxb1, Ch::Spn7RDxb1, Ch::Spn8RDxb1, Ch::Spn9RDxb1],
    [Ch::Spn1RDxb2, Ch::Spn2RDxb2, Ch::Spn3RDxb2, Ch::Spn4RDxb2, Ch::Spn5RDxb2, Ch::Spn6RDxb2, Ch::Spn7RDxb2, Ch::Spn8RDxb2, Ch::Spn9RDxb2],
    [Ch::Spn1RDxb3, Ch::Spn2RDxb3, Ch::Spn3RDxb3, Ch::Spn4RDxb3, Ch::Spn5RDxb3, Ch::Spn6RDxb3, Ch::Spn7RDxb3, Ch::Spn8RDxb3, Ch::Spn9RDxb3],
];
pub const SpnRDyb: [[Ch; 9]; 3] = [
    [Ch::Spn1RDyb1, Ch::Spn2RDyb1, Ch::Spn3RDyb1, Ch::Spn4RDyb1, Ch::Spn5RDyb1, Ch::Spn6RDyb1, Ch::Spn7RDyb1, Ch::Spn8RDyb1, Ch::Spn9RDyb1],
    [Ch::Spn1RDyb2, Ch::Spn2RDyb2, Ch::Spn3RDyb2, Ch::Spn4RDyb2, Ch::Spn5RDyb2, Ch::Spn6RDyb2, Ch::Spn7RDyb2, Ch::Spn8RDyb2, Ch::Spn9RDyb2],
    [Ch::Spn1RDyb3, Ch::Spn2RDyb3, Ch::Spn3RDyb3, Ch::Spn4RDyb3, Ch::Spn5RDyb3, Ch::Spn6RDyb3, Ch::Spn7RDyb3, Ch::Spn8RDyb3, Ch::Spn9RDyb3],
];
pub const SpnRDzb: [[Ch; 9]; 3] = [
    [Ch::Spn1RDzb1, Ch::Spn2RDzb1, Ch::Spn3RDzb1, Ch::Spn4RDzb1, Ch::Spn5RDzb1, Ch::Spn6RDzb1, Ch::Spn7RDzb1, Ch::Spn8RDzb1, Ch::Spn9RDzb1],
    [Ch::Spn1RDzb2, Ch::Spn2RDzb2, Ch::Spn3RDzb2, Ch::Spn4RDzb2, Ch::Spn5RDzb2, Ch::Spn6RDzb2, Ch::Spn7RDzb2, Ch::Spn8RDzb2, Ch::Spn9RDzb2],
    [Ch::Spn1RDzb3, Ch::Spn2RDzb3, Ch::Spn3RDzb3, Ch::Spn4RDzb3, Ch::Spn5RDzb3, Ch::Spn6RDzb3, Ch::Spn7RDzb3, Ch::Spn8RDzb3, Ch::Spn9RDzb3],
];
pub const TwHtFLxt: [Ch; 9] = [Ch::TwHt1FLxt, Ch::TwHt2FLxt, Ch::TwHt3FLxt, Ch::TwHt4FLxt, Ch::TwHt5FLxt, Ch::TwHt6FLxt, Ch::TwHt7FLxt, Ch::TwHt8FLxt, Ch::TwHt9FLxt];
pub const TwHtFLyt: [Ch; 9] = [Ch::TwHt1FLyt, Ch::TwHt2FLyt, Ch::TwHt3FLyt, Ch::TwHt4FLyt, Ch::TwHt5FLyt, Ch::TwHt6FLyt, Ch::TwHt7FLyt, Ch::TwHt8FLyt, Ch::TwHt9FLyt];
pub const TwHtFLzt: [Ch; 9] = [Ch::TwHt1FLzt, Ch::TwHt2FLzt, Ch::TwHt3FLzt, Ch::TwHt4FLzt, Ch::TwHt5FLzt, Ch::TwHt6FLzt, Ch::TwHt7FLzt, Ch::TwHt8FLzt, Ch::TwHt9FLzt];
pub const TwHtTDxt: [Ch; 9] = [Ch::TwHt1TDxt, Ch::TwHt2TDxt, Ch::TwHt3TDxt, Ch::TwHt4TDxt, Ch::TwHt5TDxt, Ch::TwHt6TDxt, Ch::TwHt7TDxt, Ch::TwHt8TDxt, Ch::TwHt9TDxt];
pub const TwHtTDyt: [Ch; 9] = [Ch::TwHt1TDyt, Ch::TwHt2TDyt, Ch::TwHt3TDyt, Ch::TwHt4TDyt, Ch::TwHt5TDyt, Ch::TwHt6TDyt, Ch::TwHt7TDyt, Ch::TwHt8TDyt, Ch::TwHt9TDyt];
pub const TwHtTDzt: [Ch; 9] = [Ch::TwHt1TDzt, Ch::TwHt2TDzt, Ch::TwHt3TDzt, Ch::TwHt4TDzt, Ch::TwHt5TDzt, Ch::TwHt6TDzt, Ch::TwHt7TDzt, Ch::TwHt8TDzt, Ch::TwHt9TDzt];
pub const TwHtRDxt: [Ch; 9] = [Ch::TwHt1RDxt, Ch::TwHt2RDxt, Ch::TwHt3RDxt, Ch::TwHt4RDxt, Ch::TwHt5RDxt, Ch::TwHt6RDxt, Ch::TwHt7RDxt, Ch::TwHt8RDxt, Ch::TwHt9RDxt];
pub const TwHtRDyt: [Ch; 9] = [Ch::TwHt1RDyt, Ch::TwHt2RDyt, Ch::TwHt3RDyt, Ch::TwHt4RDyt, Ch::TwHt5RDyt, Ch::TwHt6RDyt, Ch::TwHt7RDyt, Ch::TwHt8RDyt, Ch::TwHt9RDyt];
pub const TwHtRDzt: [Ch; 9] = [Ch::TwHt1RDzt, Ch::TwHt2RDzt, Ch::TwHt3RDzt, Ch::TwHt4RDzt, Ch::TwHt5RDzt, Ch::TwHt6RDzt, Ch::TwHt7RDzt, Ch::TwHt8RDzt, Ch::TwHt9RDzt];
pub const TwHtTPxi: [Ch; 9] = [Ch::TwHt1TPxi, Ch::TwHt2TPxi, Ch::TwHt3TPxi, Ch::TwHt4TPxi, Ch::TwHt5TPxi, Ch::TwHt6TPxi, Ch::TwHt7TPxi, Ch::TwHt8TPxi, Ch::TwHt9TPxi];
pub const TwHtTPyi: [Ch; 9] = [Ch::TwHt1TPyi, Ch::TwHt2TPyi, Ch::TwHt3TPyi, Ch::TwHt4TPyi, Ch::TwHt5TPyi, Ch::TwHt6TPyi, Ch::TwHt7TPyi, Ch::TwHt8TPyi, Ch::TwHt9TPyi];
pub const TwHtTPzi: [Ch; 9] = [Ch::TwHt1TPzi, Ch::TwHt2TPzi, Ch::TwHt3TPzi, Ch::TwHt4TPzi, Ch::TwHt5TPzi, Ch::TwHt6TPzi, Ch::TwHt7TPzi, Ch::TwHt8TPzi, Ch::TwHt9TPzi];
pub const TwHtRPxi: [Ch; 9] = [Ch::TwHt1RPxi, Ch::TwHt2RPxi, Ch::TwHt3RPxi, Ch::TwHt4RPxi, Ch::TwHt5RPxi, Ch::TwHt6RPxi, Ch::TwHt7RPxi, Ch::TwHt8RPxi, Ch::TwHt9RPxi];
pub const TwHtRPyi: [Ch; 9] = [Ch::TwHt1RPyi, Ch::TwHt2RPyi, Ch::TwHt3RPyi, Ch::TwHt4RPyi, Ch::TwHt5RPyi, Ch::TwHt6RPyi, Ch::TwHt7RPyi, Ch::TwHt8RPyi, Ch::TwHt9RPyi];
pub const TwHtRPzi: [Ch; 9] = [Ch::TwHt1RPzi, Ch::TwHt2RPzi, Ch::TwHt3RPzi, Ch::TwHt4RPzi, Ch::TwHt5RPzi, Ch::TwHt6RPzi, Ch::TwHt7RPzi, Ch::TwHt8RPzi, Ch::TwHt9RPzi];
pub const Q_BE1: [Ch; 3] = [Ch::Q_B1E1, Ch::Q_B2E1, Ch::Q_B3E1];
pub const Q_BF1: [Ch; 3] = [Ch::Q_B1F1, Ch::Q_B2F1, Ch::Q_B3F1];
pub const Q_BF2: [Ch; 3] = [Ch::Q_B1F2, Ch::Q_B2F2, Ch::Q_B3F2];
pub const QD_BE1: [Ch; 3] = [Ch::QD_B1E1, Ch::QD_B2E1, Ch::QD_B3E1];
pub const QD_BF1: [Ch; 3] = [Ch::QD_B1F1, Ch::QD_B2F1, Ch::QD_B3F1];
pub const QD_BF2: [Ch; 3] = [Ch::QD_B1F2, Ch::QD_B2F2, Ch::QD_B3F2];
pub const QD2_BE1: [Ch; 3] = [Ch::QD2_B1E1, Ch::QD2_B2E1, Ch::QD2_B3E1];
pub const QD2_BF1: [Ch; 3] = [Ch::QD2_B1F1, Ch::QD2_B2F1, Ch::QD2_B3F1];
pub const QD2_BF2: [Ch; 3] = [Ch::QD2_B1F2, Ch::QD2_B2F2, Ch::QD2_B3F2];
