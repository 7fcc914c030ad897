//! Parametric design studies (Larwood 2009, section 4.2): a study file names a base deck, the
//! wind speeds and wind files, the channels to judge and the parameters to vary; the study
//! writes each case's deck into its own folder, runs the cases (skipping those already
//! finished), and summarises DEL, AEP and maximum tip deflection per variant relative to the
//! baseline (figures 4.1-4.3).
//!
//! | module | what |
//! |---|---|
//! | [`file`] | the study file (TOML) and its errors (file:line: key) |
//! | [`edit`] | text edits of FAST files: set a value, multiply a column, absolute file names, sweep curve |
//! | [`case`] | variants × speeds × seeds, each case's deck, the run and its status file |
//! | [`decks`] | whole decks compared with the base deck: named files, or derived by the scaling recipe |
//! | [`summary`] | per-variant metrics, CSV and charts |
//! | [`reference`] | `[reference]`: published figures (table 4.5) printed beside the summary's |
//! | [`turbulence`] | the `[turbulence]` table: TurbSim inputs per speed and seed, generated fields cached on disk |
//! | [`validate`] | the whole study checked before any case runs |
//! | [`slurm`] | Slurm job-array scripts; array index from Slurm or AWS Batch |

pub mod case;
pub mod decks;
pub mod edit;
pub mod file;
pub mod slurm;
pub mod reference;
pub mod summary;
pub mod turbulence;
pub mod validate;

pub use case::{is_finished, run_case, run_case_until, write_case_deck, Case, Plan, Status, Variant};
pub use file::{Change, Study, Variation, WindSource};
pub use summary::{collect, Summary};
