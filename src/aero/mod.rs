//! AeroDyn 12.x/13 aerodynamics: blade-element momentum with tip/hub loss, generalized dynamic
//! wake, Beddoes-Leishman dynamic stall, tower shadow, and the `.opt`/`.elm` outputs.
