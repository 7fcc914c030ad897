//! AeroDyn parameters: the AeroDyn model of the validated turbine ([`crate::model::aerodyn`],
//! in SI units and radians, taken as it is by [`AeroParams::from_turbine`]) plus the constants
//! AeroDyn hard-codes.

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
    AeroSource, AirfoilSet, ElementDef, HubLoss, IndModel, InfModel, MultiTab, StallMod, TipLoss, TowerDragTable,
    TowerModel,
};

/// Everything AeroDyn reads, validated: the turbine's AeroDyn model itself (one derivation,
/// in [`crate::model::aerodyn::AeroDynModel::from_input`]); the constants AD_Init adds are
/// methods ([`AeroParams::dynin_min_mean_wind`]).
pub type AeroParams = crate::model::aerodyn::AeroDynModel;

impl AeroParams {
    /// Checks what AD_GetInput and READFL check, with messages naming the allowed values.
    /// `source` names the AeroDyn file for messages.
    pub fn validate(&self) -> crate::Result<()> {
        crate::model::aerodyn::check_tables(self.stall, &self.airfoils, &self.elements, self.dt_aero)
            .map_err(|f| crate::Error::Unsupported(f.message))
    }

    /// True when the tip-loss model is active (AeroDyn ignores TLModel under DYNIN).
    pub fn tip_loss_active(&self) -> TipLoss {
        match self.inflow {
            InfModel::Dynin => TipLoss::None,
            _ => self.tip_loss,
        }
    }

    /// True when the hub-loss model is active (ignored under DYNIN).
    pub fn hub_loss_active(&self) -> bool {
        self.inflow != InfModel::Dynin && self.hub_loss == HubLoss::Prandtl
    }
}

impl AeroParams {
    /// The AeroDyn parameters of a run, from the validated turbine: its AeroDyn model.
    /// `None` when the turbine computes no aerodynamics (CompAero = False).
    pub fn from_turbine(turbine: &crate::model::Turbine) -> Option<AeroParams> {
        turbine.aerodyn.clone()
    }

    /// Mean wind speed under which AD_Init turns DYNIN off: FAST's 8 m/s, or CurveFAST's 9 m/s
    /// for CurveFAST decks (Larwood 2009, appendix C).
    pub fn dynin_min_mean_wind(&self) -> f64 {
        if self.curvefast {
            DYNIN_MIN_MEAN_WIND_CURVEFAST
        } else {
            DYNIN_MIN_MEAN_WIND_FAST
        }
    }
}
