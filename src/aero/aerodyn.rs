//! The AeroDyn module object: AD_Init (rotor geometry, tip/hub-loss constants, the DYNIN
//! wind check) and AD_CalculateLoads (rotor parameters, DiskVel, BedUpdate, Inflow, then
//! ELEMFRC for every element), with the state kept per element and preallocated.

use super::airfoil::{beddoes_ftables, clcd, mpi2pi, FTables};
use super::bem::{reynolds, skew_correction, vind, GTechState, InductionInputs, InductionModels, VindMemory, VindOutcome};
use super::beddoes::{self, BeddoesElement, BeddoesGlobal};
use super::dynin::{DynInflow, ModeShape, RotorFlow};
use super::params::{AeroParams, IndModel, InfModel, MultiTab, StallMod};
use super::sweep::{sweep_correction, MAX_SWEEP_DEG, VERIFIED_SWEEP_DEG};
use super::tower::Tower;
use super::types::{AeroConfig, AeroLoads, AeroMarkers, Load, Marker};
use crate::inflow::{Wind, WindError};
use crate::{Error, Result, SimError};
use nalgebra::{Matrix3, Vector3};
use std::cell::Cell;
use std::f64::consts::PI;

/// The values ELEMFRC saves for a printed element (ElOutParams), blade 1 only.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ElementOutput {
    /// Element number, 1-based.
    pub element: usize,
    pub alpha_deg: f64,
    pub dyn_pres: f64,
    pub cl: f64,
    pub cd: f64,
    pub cn: f64,
    pub ct: f64,
    pub cm: f64,
    pub pitch_deg: f64,
    pub axial_ind: f64,
    pub tang_ind: f64,
    pub force_n: f64,
    pub force_t: f64,
    pub pmoment: f64,
    pub reynolds: f64,
}

/// Rotor-level values of the current aerodynamic step (MODULE Rotor and Wind).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RotorState {
    pub revs: f64,
    pub yaw_ang: f64,
    pub yaw_vel: f64,
    pub tilt: f64,
    /// DiskVel: rotor-normal, in-plane right and in-plane up components of the disk velocity.
    pub vrotor: [f64; 3],
    pub skew: bool,
    pub sdel: f64,
    pub cdel: f64,
    pub angflw: f64,
    /// Average induced velocity of the previous step (AvgInfl) and the running sum (SumInfl).
    pub avg_infl: f64,
    pub sum_infl: f64,
}

/// AeroDyn's states (x): what carries from one aerodynamic step to the next and changes the
/// loads: induction, Beddoes, dynamic inflow, the rotor values and the step clock. AeroDyn 12
/// advances them inside AD_CalculateLoads (the induction iteration starts from the last
/// step's factors), so [`calculate_loads`] writes them on a new step.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroStates {
    /// Axial and tangential induction factors, [blade * nelm + element].
    pub a: Vec<f64>,
    pub ap: Vec<f64>,
    pub vind_mem: Vec<VindMemory>,
    pub gtech: GTechState,
    pub beddoes: Vec<BeddoesElement>,
    pub beddoes_global: BeddoesGlobal,
    pub dynin: DynInflow,
    /// DYNIN currently on (AeroDyn turns it off at init for low mean wind or zero density).
    pub dyn_infl: bool,
    /// DYNIN (re)initialisation pending.
    pub dyn_init: bool,
    /// AeroDyn's global MulTabLoc.
    pub multab_loc: f64,
    pub rotor: RotorState,
    pub time: f64,
    pub old_time: f64,
    pub dt: f64,
    pub no_loads_calculated: bool,
    /// ELEMFRC's pitching-moment coefficient CMA as its last call left it: FAST is built with
    /// static locals, and BEDDOES returns without setting CMA on an airfoil of zero lift slope
    /// (the 5 MW deck's root cylinders), so such an element takes the CMA of the element
    /// computed before it.
    pub elemfrc_cma: f64,
}

/// AeroDyn's other states: the warning latches (each warning is logged once, or a few
/// times); they never change the loads.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AeroOtherStates {
    /// VIND's high-velocity warnings given so far (at most 5 are logged).
    pub vinderr_count: usize,
    /// VIND's non-convergence warning given.
    pub nonconverged_warned: bool,
    /// The tower-strike warning given (also by [`AeroDyn::wind_with_disturbance`], which reads
    /// the module only, hence the cell).
    pub strike_warned: Cell<bool>,
    /// CurveFAST: the warning for a sweep angle past the verified range given.
    pub sweep_warned: bool,
}

/// AeroDyn's workspace: search hints and scratch of one load calculation; any content gives
/// the same loads, so it is no state.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroWorkspace {
    /// Per element, the alpha-table bin of its last Beddoes look-up.
    pub alpha_hints: Vec<usize>,
}

/// AeroDyn's inputs (u) for one load calculation (AD_CalculateLoads' arguments): the time,
/// the element and rotor motions, the wind, and ADIntrfaceOptions.
#[derive(Debug, Clone, Copy)]
pub struct AeroInputs<'a> {
    pub time: f64,
    /// The markers (InputMarkers, ADInterfaceComponents), checked against the rotor's size.
    pub markers: &'a AeroMarkers,
    pub wind: &'a Wind,
    /// ADIntrfaceOptions%SetMulTabLoc / MulTabLoc per element, [blade * nelm + element].
    pub set_multab: &'a [Option<f64>],
    /// ADIntrfaceOptions%LinearizeFlag: recompute the loads at every call, also at the time of
    /// the last calculation (the states then step by zero time).
    pub linearize: bool,
}

/// AeroDyn outputs besides the loads.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroOutputs {
    pub loads: AeroLoads,
    /// Angle of attack (rad) and relative speed squared, [blade * nelm + element].
    pub alpha: Vec<f64>,
    pub w2: Vec<f64>,
    /// Printed elements of blade 1, in element order.
    pub printed: Vec<ElementOutput>,
    /// Wind at the last element of blade 1 (VXSAV, VYSAV, VZSAV).
    pub v_last_element: [f64; 3],
    /// Elements flagged WIND (0-based, in element order) and the wind at each of them on every
    /// blade (SaveVX, SaveVY, SaveVZ): `wind_at_elements[blade][k]`.
    pub wind_elements: Vec<usize>,
    pub wind_at_elements: Vec<Vec<[f64; 3]>>,
    /// CurveFAST: local sweep angle Λ (rad) of eq. 3.26, [blade * nelm + element]; zero on
    /// blades without the sweep correction.
    pub sweep: Vec<f64>,
}

/// The parameters AD_Init derives (OpenFAST "parameters" besides [`AeroParams`]): fixed for the
/// run once the rotor's initial configuration is known.
#[derive(Debug, Clone)]
pub struct AeroDerived {
    /// The airfoil tables as the look-ups use them.
    ftables: Vec<FTables>,
    /// The tower influence model.
    tower: Tower,
    nb: usize,
    nelm: usize,
    /// Rotor radius R = TipRadius cos(precone), hub radius (along the span), and its projection.
    r: f64,
    hub_radius: f64,
    rhub: f64,
    /// Tip- and hub-loss constants per element.
    tlcnst: Vec<f64>,
    hlcnst: Vec<f64>,
    /// CurveFAST SweepAero per blade: divide CD by cos²Λ (eq. 3.26).
    sweep_aero: Vec<bool>,
}

/// The AeroDyn module: parameters (`params`, `derived`), states, other states, workspace and
/// outputs, with the wind and the interface options that make up its inputs;
/// [`AeroDyn::calculate_loads`] calls [`calculate_loads`] on them.
#[derive(Debug, Clone)]
pub struct AeroDyn {
    pub params: AeroParams,
    /// The parameters AD_Init derives from `params` and the initial configuration.
    derived: AeroDerived,
    wind: Wind,
    /// The AD_Init configuration.
    init_config: AeroConfig,
    pub states: AeroStates,
    pub other: AeroOtherStates,
    ws: AeroWorkspace,
    pub outputs: AeroOutputs,
    /// ADIntrfaceOptions: per-element MulTabLoc settings and the linearization flag.
    set_multab: Vec<Option<f64>>,
    pub linearize: bool,
}

/// OutsideTable as a sentence: the angle, the airfoil file and its range.
fn outside_table(o: &super::airfoil::OutsideTable, foil: &super::params::AirfoilSet) -> String {
    let range = match (foil.alpha.first(), foil.alpha.last()) {
        (Some(a), Some(b)) => format!(", which covers {:.2} to {:.2} deg", a.to_degrees(), b.to_degrees()),
        _ => String::new(),
    };
    if o.alpha_deg.is_finite() {
        format!("the angle of attack {:.3} deg is outside the table of airfoil file #{} ({}){range}", o.alpha_deg, o.foil + 1, foil.name)
    } else {
        format!(
            "the angle of attack is not a number (the element's inflow is not finite: check the wind file and the inputs of the element's motion), airfoil file #{} ({})",
            o.foil + 1,
            foil.name
        )
    }
}

fn sim_err(time: f64, what: String, reason: impl std::fmt::Display) -> Error {
    Error::Sim(SimError { time, dof: what, reason: reason.to_string() })
}

impl AeroDyn {
    /// AD_Init from validated parameters, the wind and the initial configuration. The wind's
    /// reference height and width are set to HH and 2R as WindInf_Init receives them.
    pub fn new(params: AeroParams, mut wind: Wind, config: &AeroConfig) -> Result<AeroDyn> {
        params.validate()?;
        let nb = config.blade.len();
        if nb < 1 {
            return Err(Error::Unsupported("AeroDyn cannot run without blades in the model".into()));
        }
        let nelm = params.elements.len();
        let hub_row0 = config.hub.axis(0);
        let hub_radius = (config.blade[0].position - config.hub.position).dot(&config.blade[0].axis(2));
        for (k, b) in config.blade.iter().enumerate().skip(1) {
            let hr = (b.position - config.hub.position).dot(&b.axis(2));
            if (hr - hub_radius).abs() > 0.001 {
                log::warn!("AeroDyn: hub radius of blade {} differs from blade 1; using blade 1's", k + 1);
                break;
            }
        }
        let tip_radius = config.blade_length + hub_radius;
        let precone = config.blade[0].axis(2).dot(&hub_row0).clamp(-1.0, 1.0).asin();
        let cos_pc = precone.cos();
        let r = tip_radius * cos_pc;
        let rhub = hub_radius * cos_pc;
        check_r_comp(&params, hub_radius, tip_radius)?;

        let mut tlcnst = vec![0.0; nelm];
        let mut hlcnst = vec![0.0; nelm];
        for (i, e) in params.elements.iter().enumerate() {
            let er = e.relm * cos_pc;
            if er == 0.0 {
                return Err(params.source.element_error(
                    i,
                    &format!("RElm({})", i + 1),
                    "= 0 (with PreCone): the tip-loss constant of the element cannot be computed".to_string(),
                ));
            }
            tlcnst[i] = 0.5 * nb as f64 * (r - er) / er;
            if rhub > 0.001 {
                hlcnst[i] = 0.5 * nb as f64 * (er - rhub) / rhub;
            }
        }

        if let Wind::HubHeight(h) = &mut wind {
            h.ref_ht = params.ref_ht;
            h.ref_width = 2.0 * r;
        }

        let mut dyn_infl = params.inflow == InfModel::Dynin;
        let dyn_init = dyn_infl;
        if dyn_infl && params.rho == 0.0 {
            log::warn!("air density is zero; dynamic inflow turned off");
            dyn_infl = false;
        }
        if dyn_infl && wind.dynin_check_mean() < params.dynin_min_mean_wind() {
            log::warn!(
                "estimated average wind speed in the wind file is less than {} m/s; dynamic inflow turned off",
                params.dynin_min_mean_wind()
            );
            dyn_infl = false;
        }

        let ftables = if params.stall == StallMod::Beddoes {
            params.airfoils.iter().map(beddoes_ftables).collect()
        } else {
            vec![FTables::default(); params.airfoils.len()]
        };
        let tower = Tower::new(&params.tower);
        let n = nb * nelm;
        let printed = params
            .elements
            .iter()
            .enumerate()
            .filter(|(_, e)| e.print)
            .map(|(i, _)| ElementOutput { element: i + 1, ..Default::default() })
            .collect();
        let loads = AeroLoads { blade: vec![vec![Load::default(); nelm]; nb] };
        let wind_elements: Vec<usize> =
            params.elements.iter().enumerate().filter(|(_, e)| e.print_wind).map(|(i, _)| i).collect();
        let wind_at_elements = vec![vec![[0.0; 3]; wind_elements.len()]; nb];
        if config.sweep_aero.len() > nb {
            return Err(Error::Unsupported(format!(
                "AeroDyn: sweep-correction flags given for {} blades, the rotor has {nb}",
                config.sweep_aero.len()
            )));
        }
        let sweep_aero = (0..nb).map(|k| config.sweep_aero.get(k).copied().unwrap_or(false)).collect();
        Ok(AeroDyn {
            derived: AeroDerived { ftables, tower, nb, nelm, r, hub_radius, rhub, tlcnst, hlcnst, sweep_aero },
            wind,
            init_config: config.clone(),
            states: AeroStates {
                a: vec![0.0; n],
                ap: vec![0.0; n],
                vind_mem: vec![VindMemory::default(); n],
                gtech: GTechState::default(),
                beddoes: vec![BeddoesElement::default(); n],
                beddoes_global: BeddoesGlobal::default(),
                dynin: DynInflow::new(nb, nelm),
                dyn_infl,
                dyn_init,
                multab_loc: 0.0,
                rotor: RotorState::default(),
                time: 0.0,
                old_time: 0.0,
                dt: 0.0,
                no_loads_calculated: true,
                elemfrc_cma: 0.0,
            },
            other: AeroOtherStates::default(),
            ws: AeroWorkspace { alpha_hints: vec![0; n] },
            outputs: AeroOutputs {
                loads,
                alpha: vec![0.0; n],
                w2: vec![0.0; n],
                printed,
                v_last_element: [0.0; 3],
                wind_elements,
                wind_at_elements,
                sweep: vec![0.0; n],
            },
            set_multab: vec![None; n],
            linearize: false,
            params,
        })
    }

    /// AD_Init from the AeroDyn input file as the readers loaded it, the wind read from the file
    /// it names (see [`Wind::read`] with `input.Wind`) and the initial turbine configuration.
    pub fn init(input: &crate::input::aerodyn::AeroDynInput, wind: Wind, config: &AeroConfig) -> Result<AeroDyn> {
        AeroDyn::new(crate::model::aerodyn::AeroDynModel::from_input(input, None)?, wind, config)
    }

    /// [`AeroDyn::init`] reading the wind file the input names.
    pub fn init_reading_wind(input: &crate::input::aerodyn::AeroDynInput, config: &AeroConfig) -> Result<AeroDyn> {
        let wind = Wind::read(&input.Wind)?;
        AeroDyn::init(input, wind, config)
    }

    /// The parameters AD_Init derived (the `d` of [`calculate_loads`]).
    pub fn derived(&self) -> &AeroDerived {
        &self.derived
    }
    pub fn num_blades(&self) -> usize {
        self.derived.nb
    }
    pub fn num_elements(&self) -> usize {
        self.derived.nelm
    }
    /// Rotor radius R = TipRadius cos(precone) (m), as the `.opt` reports it.
    pub fn rotor_radius(&self) -> f64 {
        self.derived.r
    }
    /// Hub radius along the span (m).
    pub fn hub_radius(&self) -> f64 {
        self.derived.hub_radius
    }
    /// Hub radius projected on the rotor plane (RHub, m), as the `.opt` reports it.
    pub fn hub_radius_projected(&self) -> f64 {
        self.derived.rhub
    }
    pub fn tip_loss_constants(&self) -> &[f64] {
        &self.derived.tlcnst
    }
    pub fn hub_loss_constants(&self) -> &[f64] {
        &self.derived.hlcnst
    }
    /// AD_GetConstant('RefHt'), ('AirDensity'), ('KinVisc'), ('DTAero').
    pub fn ref_ht(&self) -> f64 {
        self.params.ref_ht
    }
    pub fn air_density(&self) -> f64 {
        self.params.rho
    }
    pub fn kin_visc(&self) -> f64 {
        self.params.kin_visc
    }
    pub fn dt_aero(&self) -> f64 {
        self.params.dt_aero
    }
    /// Whether DYNIN is currently active (false after the init check turned it off).
    pub fn dynamic_inflow_active(&self) -> bool {
        self.states.dyn_infl
    }
    pub fn wind(&self) -> &Wind {
        &self.wind
    }
    /// Mutable access to the wind (linearization perturbations, FAST_Lin).
    pub fn wind_mut(&mut self) -> &mut Wind {
        &mut self.wind
    }
    /// The time of the last load calculation (AeroDyn's Time).
    pub fn time(&self) -> f64 {
        self.states.time
    }
    pub fn loads(&self) -> &AeroLoads {
        &self.outputs.loads
    }
    /// AD_GetCurrentValue('AvgInfl').
    pub fn avg_infl(&self) -> f64 {
        self.states.rotor.avg_infl
    }
    /// AD_GetCurrentValue('W2', blade, element) (0-based indices).
    pub fn w2(&self, blade: usize, element: usize) -> f64 {
        self.outputs.w2[blade * self.derived.nelm + element]
    }
    /// AD_GetCurrentValue('Alpha', blade, element) in radians (0-based indices).
    pub fn alpha(&self, blade: usize, element: usize) -> f64 {
        self.outputs.alpha[blade * self.derived.nelm + element]
    }
    /// Axial and tangential induction factors of an element.
    pub fn induction(&self, blade: usize, element: usize) -> (f64, f64) {
        let i = blade * self.derived.nelm + element;
        (self.states.a[i], self.states.ap[i])
    }
    pub fn printed_elements(&self) -> &[ElementOutput] {
        &self.outputs.printed
    }
    /// The configuration AD_Init received.
    pub fn initial_config(&self) -> &AeroConfig {
        &self.init_config
    }
    pub fn rotor_state(&self) -> &RotorState {
        &self.states.rotor
    }
    /// Whether blade `blade` (0-based) has CurveFAST's sweep-corrected drag (SweepAero).
    pub fn sweep_aero(&self, blade: usize) -> bool {
        self.derived.sweep_aero.get(blade).copied().unwrap_or(false)
    }
    /// The local sweep angle Λ (rad) of the last load calculation (0-based indices); zero on a
    /// blade without SweepAero.
    pub fn sweep_angle(&self, blade: usize, element: usize) -> f64 {
        self.outputs.sweep[blade * self.derived.nelm + element]
    }

    /// AD_GetUndisturbedWind.
    pub fn undisturbed_wind(&self, time: f64, position: &[f64; 3]) -> std::result::Result<[f64; 3], WindError> {
        self.wind.velocity(time, position)
    }

    /// AD_WindVelocityWithDisturbance at AeroDyn's current time: the wind with the tower effect
    /// (used for the blade elements and by FAST's tail-fin aerodynamics).
    pub fn wind_with_disturbance(&self, position: &[f64; 3]) -> std::result::Result<[f64; 3], WindError> {
        self.wind_at(self.states.time, position)
    }

    fn wind_at(&self, time: f64, position: &[f64; 3]) -> std::result::Result<[f64; 3], WindError> {
        Ok(self.disturbed(self.wind.velocity(time, position)?, position))
    }

    /// The tower effect on the undisturbed wind `v` at `position`.
    fn disturbed(&self, v: [f64; 3], position: &[f64; 3]) -> [f64; 3] {
        disturb(&self.params, &self.derived, &self.other.strike_warned, v, position)
    }

    /// ADIntrfaceOptions%SetMulTabLoc / MulTabLoc for one element (0-based indices).
    pub fn set_multab_loc(&mut self, blade: usize, element: usize, value: Option<f64>) {
        self.set_multab[blade * self.derived.nelm + element] = value;
    }

    /// The element markers AD_Init returns: positions relative to the blade root along the
    /// span (RELM - HubRadius) and orientations from the aerodynamic twist.
    pub fn initial_element_markers(&self) -> Vec<Vec<Marker>> {
        let per_blade: Vec<Marker> = self
            .params
            .elements
            .iter()
            .map(|e| {
                let (s, c) = e.twist.sin_cos();
                Marker {
                    position: Vector3::new(0.0, 0.0, e.relm - self.derived.hub_radius),
                    orientation: Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                    ..Default::default()
                }
            })
            .collect();
        vec![per_blade; self.derived.nb]
    }

    /// Whether [`AeroDyn::calculate_loads`] at `time` computes new loads (the first call, or
    /// DTAero elapsed since the last calculation) rather than returning the last ones; when
    /// linearizing it computes them in any case.
    #[inline]
    pub fn is_new_step(&self, time: f64) -> bool {
        is_new_step(&self.params, &self.states, time)
    }

    /// Whether [`AeroDyn::calculate_loads`] at `time` reads the markers at all.
    #[inline]
    pub fn reads_markers(&self, time: f64) -> bool {
        self.linearize || self.is_new_step(time)
    }

    /// AD_CalculateLoads: the loads per unit length on every element at `time`, recomputed when
    /// DTAero has elapsed since the last calculation (or on the first call, or when linearizing)
    /// and returned unchanged otherwise: [`calculate_loads`] on the module's parameters, states,
    /// other states, workspace and outputs, with the markers, the wind and the interface options.
    pub fn calculate_loads(&mut self, time: f64, markers: &AeroMarkers) -> Result<&AeroLoads> {
        let u = AeroInputs { time, markers, wind: &self.wind, set_multab: &self.set_multab, linearize: self.linearize };
        calculate_loads(&self.params, &self.derived, &mut self.states, &u, &mut self.other, &mut self.ws, &mut self.outputs)
    }
}

/// [`calculate_loads`]'s arguments borrowed for the element calculations.
struct LoadsCall<'a> {
    p: &'a AeroParams,
    d: &'a AeroDerived,
    x: &'a mut AeroStates,
    other: &'a mut AeroOtherStates,
    ws: &'a mut AeroWorkspace,
    y: &'a mut AeroOutputs,
}

/// Whether AD_CalculateLoads at `time` computes new loads: the first call, or DTAero elapsed
/// since the last calculation.
#[inline]
fn is_new_step(p: &AeroParams, x: &AeroStates, time: f64) -> bool {
    let one_plus_eps = 1.0 + f32::EPSILON as f64;
    x.no_loads_calculated || time * one_plus_eps - x.old_time >= p.dt_aero
}

/// The tower effect (AD_WindVelocityWithDisturbance's TwrShadow/NewTower) on the undisturbed
/// wind `v` at `position`; latches the tower-strike warning in `strike_warned`.
#[inline(always)]
fn disturb(p: &AeroParams, d: &AeroDerived, strike_warned: &Cell<bool>, mut v: [f64; 3], position: &[f64; 3]) -> [f64; 3] {
    let mut warned = strike_warned.get();
    d.tower.disturb(&mut v, position, p.ref_ht, p.kin_visc, &mut warned);
    strike_warned.set(warned);
    v
}

/// AeroDyn's Reynolds switch: RENUM with at least one multi-table file.
fn reynolds_active(p: &AeroParams) -> bool {
    p.multi_tab == MultiTab::ReNum && p.airfoils.iter().any(|f| f.num_tables() > 1)
}

/// AD_CalculateLoads with its arguments: the parameters read (`p`) and derived by AD_Init
/// (`d`), the states `x`, the inputs `u`, the other states `other`, the workspace `ws` and the
/// outputs `y`. On a new step (the first call, or DTAero elapsed since the last calculation;
/// at every call when `u.linearize`) it advances `x` to `u.time`, writes the loads and the
/// element outputs into `y` and may set the warning latches in `other`; otherwise it returns
/// the loads of `y` untouched. From equal `x`, `u` and `other` it gives the same `y` bit for
/// bit, whatever `ws` holds.
pub fn calculate_loads<'y>(
    p: &AeroParams,
    d: &AeroDerived,
    x: &mut AeroStates,
    u: &AeroInputs,
    other: &mut AeroOtherStates,
    ws: &mut AeroWorkspace,
    y: &'y mut AeroOutputs,
) -> Result<&'y AeroLoads> {
    #[cfg(target_arch = "x86_64")]
    if crate::structure::avx2_fma() {
        // SAFETY: the CPU has AVX2 and FMA, checked just above.
        return unsafe { calculate_loads_avx2(p, d, x, u, other, ws, y) };
    }
    calculate_loads_body(p, d, x, u, other, ws, y)
}

/// AD_CalculateLoads ([`calculate_loads`]) compiled for AVX2 + FMA (see
/// [`crate::structure::avx2_fma`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn calculate_loads_avx2<'y>(
    p: &AeroParams,
    d: &AeroDerived,
    x: &mut AeroStates,
    u: &AeroInputs,
    other: &mut AeroOtherStates,
    ws: &mut AeroWorkspace,
    y: &'y mut AeroOutputs,
) -> Result<&'y AeroLoads> {
    calculate_loads_body(p, d, x, u, other, ws, y)
}

/// The body of AD_CalculateLoads (inlined into each compiled copy of [`calculate_loads`]).
#[inline(always)]
fn calculate_loads_body<'y>(
    p: &AeroParams,
    d: &AeroDerived,
    x: &mut AeroStates,
    u: &AeroInputs,
    other: &mut AeroOtherStates,
    ws: &mut AeroWorkspace,
    y: &'y mut AeroOutputs,
) -> Result<&'y AeroLoads> {
    let (time, markers) = (u.time, u.markers);
    if markers.blade.len() != d.nb
        || markers.blade.iter().any(|b| b.len() != d.nelm)
        || markers.blade_root.len() != d.nb
    {
        return Err(Error::Unsupported(format!(
            "AeroDyn markers must be {} blades x {} elements with {} blade roots",
            d.nb, d.nelm, d.nb
        )));
    }
    let new_step = is_new_step(p, x, time);
    let st = &mut *x;
    if new_step {
        st.dt = time - st.old_time;
        st.old_time = time;
    } else if !u.linearize {
        return Ok(&y.loads);
    }
    st.time = time;

    let hub = &markers.hub;
    let rf = &markers.rotor_furl;
    let rs = &mut st.rotor;
    rs.revs = (hub.rotation_vel - rf.rotation_vel).dot(&hub.axis(0)).abs();
    let o = &rf.orientation;
    rs.yaw_ang = (-o[(0, 1)]).atan2(o[(0, 0)]);
    let (syaw, cyaw) = rs.yaw_ang.sin_cos();
    rs.tilt = o[(0, 2)].atan2((o[(0, 0)] * o[(0, 0)] + o[(0, 1)] * o[(0, 1)]).sqrt());
    let (stilt, ctilt) = rs.tilt.sin_cos();
    let w_rf_nac = rf.rotation_vel[2] - markers.nacelle.rotation_vel[2];
    let w_nac_twr = markers.nacelle.rotation_vel[2] - markers.tower.rotation_vel[2];
    let w_twr = markers.tower.rotation_vel[2];
    let r_rf = hub.position - rf.position;
    let r_nac = hub.position - markers.nacelle.position;
    let r_twr = hub.position - markers.tower.position;
    rs.yaw_vel = (w_rf_nac * r_rf[1] + w_nac_twr * r_nac[1] + w_twr * r_twr[1]) * syaw
        - (w_rf_nac * r_rf[0] + w_nac_twr * r_nac[0] + w_twr * r_twr[0]) * cyaw;

    rs.avg_infl = rs.sum_infl * 2.0 / (d.r * d.r * d.nb as f64);
    rs.sum_infl = 0.0;

    // DiskVel
    let av = u.wind.disk_velocity(time);
    let vxy = av[0] * cyaw - av[1] * syaw;
    rs.vrotor = [vxy * ctilt + av[2] * stilt, av[0] * syaw + av[1] * cyaw + rs.yaw_vel, -vxy * stilt + av[2] * ctilt];
    if !st.dyn_infl {
        let vinplane = (rs.vrotor[1] * rs.vrotor[1] + rs.vrotor[2] * rs.vrotor[2]).sqrt();
        if vinplane >= 1.0e-3 {
            rs.skew = true;
            rs.sdel = rs.vrotor[1] / vinplane;
            rs.cdel = -rs.vrotor[2] / vinplane;
            rs.angflw = (rs.vrotor[0] - rs.avg_infl).abs().atan2(vinplane);
        } else {
            rs.skew = false;
        }
    }

    if p.stall == StallMod::Beddoes {
        for b in st.beddoes.iter_mut() {
            b.update();
        }
    }

    let wake = p.wake != IndModel::None;
    if wake && st.dyn_infl {
        let flow = RotorFlow { r: d.r, revs: rs.revs, rho: p.rho, dt: st.dt, vrotor: rs.vrotor };
        if st.dyn_init && time > 0.0 {
            let mean_a = st.a.iter().sum::<f64>() / st.a.len() as f64;
            st.dynin.infinit(&flow, mean_a).map_err(|e| sim_err(time, "AeroDyn dynamic inflow".into(), e.to_string()))?;
            st.dynin.reset_old();
            st.dyn_init = false;
            rs.skew = false;
        }
        st.dynin.infupdt();
        st.dynin.get_phi_lq();
        if time > 1.0 {
            st.dynin.infdist(&flow).map_err(|e| sim_err(time, "AeroDyn dynamic inflow".into(), e.to_string()))?;
        }
    }

    let two_pi_nb = 2.0 * PI / d.nb as f64;
    // Fixed over the call (and the run): hoisted out of the element loop.
    let reynolds_on = reynolds_active(p);
    let wind_zero = DynInflow::wind_azimuth_zero(&x.rotor.vrotor);
    let mut c = LoadsCall { p, d, x: &mut *x, other: &mut *other, ws: &mut *ws, y: &mut *y };
    let wind_now = u.wind.at_time(time);
    for ib in 0..d.nb {
        let root_row0 = markers.blade_root[ib].axis(0);
        let h2 = hub.axis(2);
        let psi = (-h2.dot(&rf.axis(1))).atan2(h2.dot(&rf.axis(2))) + PI + ib as f64 * two_pi_nb;
        // The azimuthal half of the mode shapes is the same for all the blade's elements.
        let mut harmonics: Option<ModeShape> = None;
        for j in 0..d.nelm {
            let m = &markers.blade[ib][j];
            let (e0, e1) = (m.axis(0), m.axis(1));
            let pitnow = -(-root_row0.dot(&e1)).atan2(root_row0.dot(&e0));
            let (spitch, cpitch) = pitnow.sin_cos();
            let dpos = m.position - hub.position;
            let rlocal = (dpos.dot(&hub.axis(1)).powi(2) + dpos.dot(&hub.axis(2)).powi(2)).sqrt();
            if let Some(v) = u.set_multab[ib * d.nelm + j] {
                c.x.multab_loc = v;
            }
            let pos = [m.position[0], m.position[1], m.position[2]];
            // (a match, not a closure: the tower influence is inlined into this copy)
            let vel = match u.wind.velocity_at(&wind_now, &pos) {
                Ok(v) => disturb(p, d, &c.other.strike_warned, v, &pos),
                Err(e) => return Err(sim_err(time, p.source.element_name(ib, j), e)),
            };
            let v = Vector3::new(vel[0], vel[1], vel[2]);
            let vnrotor2 = (v[2] * stilt + (v[0] * cyaw - v[1] * syaw) * ctilt).powi(2);
            let tvec = -spitch * e0 + cpitch * e1;
            let vt = tvec.dot(&(v - m.translation_vel));
            let nvec = cpitch * e0 + spitch * e1;
            let vnw = nvec.dot(&v);
            let vnb = -nvec.dot(&m.translation_vel);
            let cd_factor = if d.sweep_aero[ib] { c.sweep_cd_factor(time, ib, j, markers)? } else { 1.0 };
            // VINDINF and GetRM share the element's mode shapes (GetRM runs whenever
            // either flag is set, so xphi's radius check fails exactly where it did).
            let shape = if c.x.dyn_infl || c.x.dyn_init {
                let h = *harmonics.get_or_insert_with(|| ModeShape::harmonics(psi, wind_zero));
                Some(
                    h.at_radius(rlocal, d.r)
                        .map_err(|e| sim_err(time, p.source.element_name(ib, j), e.to_string()))?,
                )
            } else {
                None
            };
            let (dfn, dft, pma) = c.element_forces(ib, j, psi, rlocal, pitnow, vnrotor2, vt, vnw, vnb, cd_factor, shape.as_ref(), reynolds_on)?;
            if let Some(shape) = &shape {
                c.x.dynin.get_rm(ib, j, d.r, dfn, dft, p.wake == IndModel::Swirl, shape);
            }
            let dr = p.elements[j].dr;
            let l = &mut c.y.loads.blade[ib][j];
            l.force = Vector3::new((dfn * cpitch + dft * spitch) / dr, (dfn * spitch - dft * cpitch) / dr, 0.0);
            l.moment = Vector3::new(0.0, 0.0, pma / dr);
            if ib == 0 && j + 1 == d.nelm {
                c.y.v_last_element = vel;
            }
            if p.elements[j].print_wind {
                if let Ok(k) = c.y.wind_elements.binary_search(&j) {
                    c.y.wind_at_elements[ib][k] = vel;
                }
            }
        }
    }
    x.no_loads_calculated = false;
    Ok(&y.loads)
}


impl LoadsCall<'_> {
    /// CurveFAST eq. 3.26: the factor 1/cos²Λ on the drag coefficient of element `j` of blade
    /// `ib` (see [`sweep_correction`]), saving Λ; warns once past the 20° the dissertation
    /// verified and stops past 60°.
    fn sweep_cd_factor(&mut self, time: f64, ib: usize, j: usize, markers: &AeroMarkers) -> Result<f64> {
        let s = sweep_correction(&markers.blade_root[ib], &markers.hub.position, &markers.blade[ib][j]);
        self.y.sweep[ib * self.d.nelm + j] = s.lambda;
        let deg = s.lambda.to_degrees().abs();
        if deg > MAX_SWEEP_DEG {
            return Err(sim_err(
                time,
                self.p.source.element_name(ib, j),
                format!("local sweep angle {deg:.1} deg exceeds the {MAX_SWEEP_DEG} deg limit of the sweep correction (SweepAero)"),
            ));
        }
        if deg > VERIFIED_SWEEP_DEG && !self.other.sweep_warned {
            self.other.sweep_warned = true;
            log::warn!(
                "local sweep angle {deg:.1} deg at blade {} element {} (t = {time} s) is past the {VERIFIED_SWEEP_DEG} deg to which the sweep correction was verified",
                ib + 1,
                j + 1
            );
        }
        Ok(s.cd_factor)
    }

    /// ELEMFRC: the normal and tangential forces and the pitching moment of one element
    /// (N, N, N·m over the element length), updating its induction and stall states.
    /// `cd_factor` is CurveFAST's 1/cos²Λ on the drag coefficient (eq. 3.26), 1 for AeroDyn.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn element_forces(
        &mut self,
        ib: usize,
        j: usize,
        psi: f64,
        rlocal: f64,
        pitnow: f64,
        vnrotor2: f64,
        mut vt: f64,
        vnw: f64,
        vnb: f64,
        cd_factor: f64,
        shape: Option<&ModeShape>,
        reynolds_on: bool,
    ) -> Result<(f64, f64, f64)> {
        let idx = ib * self.d.nelm + j;
        let e = self.p.elements[j];
        let foil = &self.p.airfoils[e.foil];
        let st = &mut *self.x;
        let time = st.time;
        let initial = st.no_loads_calculated;
        let wake = self.p.wake != IndModel::None;
        let swirl = self.p.wake == IndModel::Swirl;
        let what = || self.p.source.element_name(ib, j);
        if rlocal < 0.01 {
            st.a[idx] = 0.0;
            st.ap[idx] = 0.0;
        } else if st.dyn_infl && self.d.r * st.rotor.revs < 2.0 {
            st.a[idx] = 0.0;
            st.ap[idx] = 0.0;
            st.dyn_init = true;
        } else if wake && !initial {
            if st.dyn_infl {
                let shape = shape.expect("mode shapes are computed whenever DYNIN is on");
                let (a, vt_new) = st.dynin.vindinf(vnw, vnb, vt, swirl, shape);
                st.a[idx] = a;
                vt = vt_new;
            } else {
                let (drag_axial, drag_tangential) = (self.p.inflow.EquilDA(), self.p.inflow.EquilDT());
                let inp = InductionInputs {
                    vnw,
                    vnb,
                    vt,
                    vnrotor2,
                    pitnow,
                    rlocal,
                    r: self.d.r,
                    chord: e.chord,
                    num_blades: self.d.nb,
                    j,
                    nelm: self.d.nelm,
                    tlcnst: self.d.tlcnst[j],
                    hlcnst: self.d.hlcnst[j],
                };
                let models = InductionModels {
                    tip: self.p.tip_loss_active(),
                    hub: self.p.hub_loss_active(),
                    swirl,
                    equil_dt: drag_tangential,
                    eq_aid_mult: if drag_axial { 1.0 } else { 0.0 },
                    atoler: self.p.atoler,
                    cd_factor,
                };
                let (mut a, mut ap) = (st.a[idx], st.ap[idx]);
                let outcome = vind(
                    &inp,
                    &models,
                    foil,
                    e.foil,
                    &mut st.vind_mem[idx],
                    &mut a,
                    &mut ap,
                    &mut vt,
                    &mut st.multab_loc,
                    &mut st.gtech,
                )
                .map_err(|o| sim_err(time, what(), outside_table(&o, foil)))?;
                st.a[idx] = a;
                st.ap[idx] = ap;
                match outcome {
                    VindOutcome::HighVelocity if self.other.vinderr_count < 5 => {
                        self.other.vinderr_count += 1;
                        log::warn!("high velocity during induction factor calculation at blade {} element {} (VNW = {vnw}, VNB = {vnb}, VT = {vt})", ib + 1, j + 1);
                    }
                    VindOutcome::NotConverged if !self.other.nonconverged_warned => {
                        self.other.nonconverged_warned = true;
                        log::warn!("induction factor did not converge at blade {} element {}; previous factors used", ib + 1, j + 1);
                    }
                    _ => {}
                }
                if st.rotor.skew {
                    let rs = &st.rotor;
                    st.a[idx] = skew_correction(st.a[idx], rlocal, self.d.r, psi, rs.angflw, rs.sdel, rs.cdel);
                }
            }
        } else {
            st.a[idx] = 0.0;
            st.ap[idx] = 0.0;
        }
        let vinduced = vnw * st.a[idx];
        let vn = vnw + vnb - vinduced;
        st.rotor.sum_infl += vinduced * rlocal * e.dr;
        let phi = vn.atan2(vt);
        let alpha = mpi2pi(phi - pitnow);
        self.y.alpha[idx] = alpha;
        let w2 = vn * vn + vt * vt;
        self.y.w2[idx] = w2;
        let renum = reynolds(w2.sqrt(), e.chord, self.p.kin_visc);
        if reynolds_on {
            st.multab_loc = renum;
        }
        let table_err = |o: super::airfoil::OutsideTable| {
            sim_err(time, what(), outside_table(&o, foil))
        };
        let (cla, cda_table, mut cma) = if self.p.stall == StallMod::Beddoes {
            if initial {
                beddoes::init(&mut st.beddoes[idx], foil, &self.d.ftables[e.foil], alpha, &mut st.multab_loc);
                clcd(foil, e.foil, alpha, &mut st.multab_loc).map_err(table_err)?
            } else {
                beddoes::coefficients(
                    &mut st.beddoes[idx],
                    &mut st.beddoes_global,
                    foil,
                    &self.d.ftables[e.foil],
                    w2,
                    alpha,
                    e.chord,
                    st.dt,
                    &mut st.multab_loc,
                    &mut self.ws.alpha_hints[idx],
                )
                .map_err(|er| sim_err(time, what(), er.to_string()))
                .map(|(cl, cd, cm)| (cl, cd, cm.unwrap_or(st.elemfrc_cma)))?
            }
        } else {
            clcd(foil, e.foil, alpha, &mut st.multab_loc).map_err(table_err)?
        };
        // Eq. 3.26 (CurveFAST): the drag acts on the full relative velocity; x * 1.0 == x keeps
        // AeroDyn's numbers bit for bit when the correction is off.
        let cda = cda_table * cd_factor;
        let qa = 0.5 * self.p.rho * w2 * e.dr * e.chord;
        let (sphi, cphi) = phi.sin_cos();
        let dfn = (cla * cphi + cda * sphi) * qa;
        let dft = (cla * sphi - cda * cphi) * qa;
        let pma = if self.p.use_cm {
            cma * qa * e.chord
        } else {
            cma = 0.0;
            0.0
        };
        st.elemfrc_cma = cma;
        if ib == 0 && e.print {
            if let Some(o) = self.y.printed.iter_mut().find(|o| o.element == j + 1) {
                let (sa, ca) = alpha.sin_cos();
                *o = ElementOutput {
                    element: j + 1,
                    alpha_deg: alpha.to_degrees(),
                    dyn_pres: 0.5 * self.p.rho * w2,
                    cl: cla,
                    cd: cda,
                    cn: cla * ca + cda * sa,
                    ct: -cda * ca + cla * sa,
                    cm: cma,
                    pitch_deg: pitnow.to_degrees(),
                    axial_ind: st.a[idx],
                    tang_ind: st.ap[idx],
                    force_n: dfn,
                    force_t: dft,
                    pmoment: pma,
                    reynolds: renum,
                };
            }
        }
        Ok((dfn, dft, pma))
    }

}
/// CheckRComp: RELM and DR must describe contiguous elements from the hub to the tip. Errors
/// name the AeroDyn file, the element's line and the structural radii it is checked against.
fn check_r_comp(p: &AeroParams, hub_radius: f64, tip_radius: f64) -> Result<()> {
    let el = &p.elements;
    let src = &p.source;
    let eps = f32::EPSILON as f64;
    let mut drn = vec![0.0; el.len()];
    drn[0] = 2.0 * (el[0].relm - hub_radius);
    let mut sum = drn[0] + hub_radius;
    let mut mismatch = None;
    if drn[0] <= eps {
        return Err(src.element_error(
            0,
            "RElm(1)",
            format!(
                "= {} m must lie beyond the hub radius {hub_radius} m from {} (AeroDyn takes HubRadius = RElm(1) - DR(1)/2)",
                el[0].relm, src.hub_rad
            ),
        ));
    }
    if (drn[0] - el[0].dr).abs() > 0.001 {
        mismatch = Some(0);
    }
    for i in 1..el.len() {
        drn[i] = 2.0 * (el[i].relm - el[i - 1].relm) - drn[i - 1];
        sum += drn[i];
        if drn[i] <= eps {
            return Err(src.element_error(
                i,
                &format!("RElm({})", i + 1),
                format!(
                    "= {} m leaves element {} no length: from the hub radius {hub_radius} m ({}) and the elements before it, DR({}) = 2 (RElm({}) - RElm({})) - DR({}) = {:.4} m (elements must follow each other from hub to tip)",
                    el[i].relm,
                    i + 1,
                    src.hub_rad,
                    i + 1,
                    i + 1,
                    i,
                    i,
                    drn[i]
                ),
            ));
        }
        if mismatch.is_none() && (drn[i] - el[i].dr).abs() > 0.001 {
            mismatch = Some(i);
        }
    }
    if let Some(i) = mismatch {
        return Err(src.element_error(
            i,
            &format!("DR({})", i + 1),
            format!(
                "= {} m does not fit RElm: elements contiguous from the hub radius {hub_radius} m ({}) need DR({}) = {:.4} m",
                el[i].dr,
                src.hub_rad,
                i + 1,
                drn[i]
            ),
        ));
    }
    if (sum - tip_radius).abs() > 0.001 {
        let last = el.len() - 1;
        return Err(src.element_error(
            last,
            &format!("RElm({}), DR({})", last + 1, last + 1),
            format!("the elements end at HubRadius + SUM(DR) = {sum} m, not at the tip radius {tip_radius} m ({})", src.tip_rad),
        ));
    }
    Ok(())
}
