//! Batch scripts for running a study's cases beyond one machine: a Slurm job array with one
//! task per case (`curvefast study FILE --case $SLURM_ARRAY_TASK_ID`), a collect job that
//! depends on it, and a submit script that chains the two with `sbatch --dependency`.

use std::path::{Path, PathBuf};

use super::file::Study;
use crate::error::{Error, Result};

/// Options of the generated job scripts.
#[derive(Debug, Clone)]
pub struct SlurmOptions {
    /// The `curvefast` executable the jobs run.
    pub exe: PathBuf,
    /// `#SBATCH --partition`, if any.
    pub partition: Option<String>,
    /// `#SBATCH --time` of each case (Slurm's format, e.g. `01:00:00`).
    pub time: Option<String>,
    /// Extra `#SBATCH` lines, without the prefix.
    pub extra: Vec<String>,
}

fn quote(p: &Path) -> String {
    let s = p.display().to_string();
    format!("'{}'", s.replace('\'', "'\\''"))
}

fn header(name: &str, log: &Path, o: &SlurmOptions) -> String {
    let mut s = format!("#!/bin/bash\n#SBATCH --job-name={name}\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --output={}\n", log.display());
    if let Some(p) = &o.partition {
        s.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    if let Some(t) = &o.time {
        s.push_str(&format!("#SBATCH --time={t}\n"));
    }
    for e in &o.extra {
        s.push_str(&format!("#SBATCH {e}\n"));
    }
    s
}

/// Writes `slurm/cases.sbatch`, `slurm/collect.sbatch` and `slurm/submit.sh` under the study's
/// output folder for `n_cases` cases; returns the submit script's path. Paths in the scripts
/// are absolute so that the jobs run from any directory.
pub fn write_scripts(study: &Study, n_cases: usize, o: &SlurmOptions) -> Result<PathBuf> {
    if n_cases == 0 {
        return Err(Error::Unsupported("the study has no cases".into()));
    }
    let out = std::path::absolute(&study.out_dir).map_err(|e| Error::io(&study.out_dir, e))?;
    let dir = out.join("slurm");
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    let file = std::path::absolute(&study.path).map_err(|e| Error::io(&study.path, e))?;
    let exe = std::path::absolute(&o.exe).map_err(|e| Error::io(&o.exe, e))?;
    let mut cases = header("curvefast-study", &dir.join("case-%a.log"), o);
    cases.push_str(&format!("#SBATCH --array=0-{}\n", n_cases - 1));
    cases.push_str(&format!("exec {} study {} --case \"$SLURM_ARRAY_TASK_ID\"\n", quote(&exe), quote(&file)));
    let mut collect = header("curvefast-collect", &dir.join("collect.log"), o);
    collect.push_str(&format!("exec {} study {} --collect\n", quote(&exe), quote(&file)));
    let submit = format!(
        "#!/bin/bash\n# Submits the study's case array and, after it, the collect job.\nset -euo pipefail\njid=$(sbatch --parsable {})\njid=${{jid%%;*}}\ncid=$(sbatch --parsable --dependency=afterany:\"$jid\" {})\necho \"cases: job $jid, collect: job ${{cid%%;*}}\"\n",
        quote(&dir.join("cases.sbatch")),
        quote(&dir.join("collect.sbatch"))
    );
    for (name, text) in [("cases.sbatch", cases), ("collect.sbatch", collect), ("submit.sh", submit)] {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| Error::io(&p, e))?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let _ = std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755));
        }
    }
    Ok(dir.join("submit.sh"))
}

/// The array index of this task from the batch system's environment:
/// `SLURM_ARRAY_TASK_ID`, else `AWS_BATCH_JOB_ARRAY_INDEX` (both 0-based here).
pub fn array_index_from_env() -> Option<std::result::Result<usize, String>> {
    for var in ["SLURM_ARRAY_TASK_ID", "AWS_BATCH_JOB_ARRAY_INDEX"] {
        if let Ok(v) = std::env::var(var) {
            return Some(v.trim().parse::<usize>().map_err(|_| format!("{var} = \"{v}\" is not a case number")));
        }
    }
    None
}
