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
