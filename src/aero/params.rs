//! AeroDyn parameters: the AeroDyn inputs of the validated turbine ([`crate::model::aerodyn`],
//! in SI units and radians) plus the constants AeroDyn hard-codes, built once per run by
//! [`AeroParams::from_turbine`].

/// Mean wind speed (m/s) under which FAST v7's AD_Init turns DYNIN off ("8 m/s is really just an
/// empirical guess"). For a full-field file the mean is the file's MeanFFWS; hub-height files
/// always pass the check.
pub const DYNIN_MIN_MEAN_WIND_FAST: f64 = 8.0;
/// The same threshold as CurveFAST (Larwood 2009, Appendix C) moved it.
pub const DYNIN_MIN_MEAN_WIND_CURVEFAST: f64 = 9.0;

/// Iteration cap of VIND's induction-factor loop.
pub const VIND_MAX_ITERATIONS: usize = 1000;

/// Beddoes time constants (BEDDAT): vortex transit time, pressure, vortex and f-parameter lags.
pub const BEDDOES_TVL: f64 = 11.0;
pub const BEDDOES_TP: f64 = 1.7;
pub const BEDDOES_TV: f64 = 6.0;
pub const BEDDOES_TF: f64 = 3.0;
/// Speed of sound used for the Beddoes Mach number (m/s, BEDDAT in SI units).
pub const SPEED_OF_SOUND: f64 = 335.0;

// The validated AeroDyn inputs' types live with the turbine model; AeroDyn's code names them here.
pub use crate::model::aerodyn::{
    AeroSource, AirfoilSet, ElementDef, HubLossModel, InflowModel, MultiTab, StallModel, TipLossModel, TowerDragTable,
    TowerModel, WakeModel,
};

/// Everything AeroDyn reads, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroParams {
    /// First line of the AeroDyn input file.
    pub title: String,
    pub stall: StallModel,
    /// USE_CM (true) / NO_CM.
    pub use_cm: bool,
    pub inflow: InflowModel,
    pub wake: WakeModel,
    /// AToler.
    pub atoler: f64,
    /// The tip- and hub-loss models as read (AeroDyn ignores them under DYNIN).
    pub tip_loss: TipLossModel,
    pub hub_loss: HubLossModel,
    /// WindFile as written in the input (for the `.opt` echo).
    pub wind_file: String,
    /// HH: wind reference height (m).
    pub ref_ht: f64,
    pub tower: TowerModel,
    /// Rho (kg/m^3).
    pub rho: f64,
    /// KinVisc (m^2/s).
    pub kin_visc: f64,
    /// DTAero (s).
    pub dt_aero: f64,
    /// Airfoil file names as written in the input (for the `.opt` echo).
    pub foil_names: Vec<String>,
    pub airfoils: Vec<AirfoilSet>,
    pub elements: Vec<ElementDef>,
    pub multi_tab: MultiTab,
    /// Mean wind speed under which DYNIN is turned off at init.
    pub dynin_min_mean_wind: f64,
    /// Where the parameters were read, for messages (empty for parameters built in code).
    pub source: AeroSource,
}

impl AeroParams {
    /// Checks what AD_GetInput and READFL check, with messages naming the allowed values.
    /// `source` names the AeroDyn file for messages.
    pub fn validate(&self) -> crate::Result<()> {
        crate::model::aerodyn::check_tables(self.stall, &self.airfoils, &self.elements, self.dt_aero)
            .map_err(|f| crate::Error::Unsupported(f.message))
    }

    /// True when the tip-loss model is active (AeroDyn ignores TLModel under DYNIN).
    pub fn tip_loss_active(&self) -> TipLossModel {
        match self.inflow {
            InflowModel::Dynin => TipLossModel::None,
            _ => self.tip_loss,
        }
    }

    /// True when the hub-loss model is active (ignored under DYNIN).
    pub fn hub_loss_active(&self) -> bool {
        matches!(self.inflow, InflowModel::Equil { .. }) && self.hub_loss == HubLossModel::Prandtl
    }
}

impl AeroParams {
    /// The AeroDyn parameters of a run, from the validated turbine: its AeroDyn inputs and the
    /// constants AD_Init adds (the DYNIN mean-wind threshold, CurveFAST's for CurveFAST decks).
    /// `None` when the turbine computes no aerodynamics (CompAero = False).
    pub fn from_turbine(turbine: &crate::model::Turbine) -> Option<AeroParams> {
        turbine.aerodyn.as_ref().map(AeroParams::from_model)
    }

    /// [`AeroParams::from_turbine`] for AeroDyn run on its own (the AeroDyn drivers, `design`):
    /// the validated AeroDyn inputs without the structural model.
    pub fn from_model(m: &crate::model::aerodyn::AeroDynModel) -> AeroParams {
        AeroParams {
            title: m.title.clone(),
            stall: m.stall,
            use_cm: m.use_cm,
            inflow: m.inflow,
            wake: m.wake,
            atoler: m.atoler,
            tip_loss: m.tip_loss,
            hub_loss: m.hub_loss,
            wind_file: m.wind_file.clone(),
            ref_ht: m.ref_ht,
            tower: m.tower.clone(),
            rho: m.rho,
            kin_visc: m.kin_visc,
            dt_aero: m.dt_aero,
            foil_names: m.foil_names.clone(),
            airfoils: m.airfoils.clone(),
            elements: m.elements.clone(),
            multi_tab: m.multi_tab,
            // Larwood (2009) appendix C: CurveFAST raised AeroDyn's DYNIN switch from 8 to 9 m/s.
            dynin_min_mean_wind: if m.curvefast { DYNIN_MIN_MEAN_WIND_CURVEFAST } else { DYNIN_MIN_MEAN_WIND_FAST },
            source: m.source.clone(),
        }
    }
}
