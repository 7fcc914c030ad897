//! Stage counters of a run, in the manner of rapier's `Counters`: one timer per stage of the
//! time loop, started and paused around each stage, and the number of right-hand-side
//! evaluations; switched off, a counter reads no clock.
//!
//! The stages do not overlap: *control*, *kinematics*, *loads*, *assembly* and *solve* are
//! the parts of each RtHS call; *integrate* is the integrator's own work between them (the
//! Runge-Kutta and Adams-Bashforth-Moulton sums, FixHSSBrTq, the azimuth wrap and the bounds
//! checks); *outputs* is CalcOuts and the writing of a row.

use std::time::{Duration, Instant};

/// A stage of the time loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Control,
    Kinematics,
    Loads,
    Assembly,
    Solve,
    Integrate,
    Outputs,
}

impl Stage {
    pub const ALL: [Stage; 7] = [Stage::Control, Stage::Kinematics, Stage::Loads, Stage::Assembly, Stage::Solve, Stage::Integrate, Stage::Outputs];

    /// The stage's name as `curvefast bench` prints it.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Control => "control",
            Stage::Kinematics => "kinematics",
            Stage::Loads => "loads",
            Stage::Assembly => "assembly",
            Stage::Solve => "solve",
            Stage::Integrate => "integrate",
            Stage::Outputs => "outputs",
        }
    }
}

/// Accumulated wall time of one stage.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timer {
    time: Duration,
    start: Option<Instant>,
}

impl Timer {
    /// Starts (or restarts) timing; a running timer keeps its start.
    pub fn start(&mut self) {
        if self.start.is_none() {
            self.start = Some(Instant::now());
        }
    }
    /// Adds the time since [`Timer::start`]; a paused timer stays as it is.
    pub fn pause(&mut self) {
        if let Some(s) = self.start.take() {
            self.time += s.elapsed();
        }
    }
    /// The accumulated time (a running timer's current interval not included).
    pub fn time(&self) -> Duration {
        self.time
    }
}

/// The stage timers of a run and its count of RtHS evaluations.
#[derive(Debug, Clone, Copy)]
pub struct Counters {
    /// Off: [`Counters::start`] and [`Counters::pause`] do nothing (the evaluations are
    /// still counted).
    pub enabled: bool,
    timers: [Timer; Stage::ALL.len()],
    pub rths_evaluations: u64,
}

impl Default for Counters {
    /// Switched on.
    fn default() -> Self {
        Counters { enabled: true, timers: [Timer::default(); Stage::ALL.len()], rths_evaluations: 0 }
    }
}

impl Counters {
    /// Switched off.
    pub fn off() -> Self {
        Counters { enabled: false, ..Default::default() }
    }
    #[inline]
    pub fn start(&mut self, s: Stage) {
        if self.enabled {
            self.timers[s as usize].start();
        }
    }
    #[inline]
    pub fn pause(&mut self, s: Stage) {
        if self.enabled {
            self.timers[s as usize].pause();
        }
    }
    /// The time spent in stage `s` so far.
    pub fn time(&self, s: Stage) -> Duration {
        self.timers[s as usize].time()
    }
    /// The time spent in all stages.
    pub fn total(&self) -> Duration {
        Stage::ALL.iter().map(|&s| self.time(s)).sum()
    }
    /// Zero times and evaluations (the switch stays).
    pub fn reset(&mut self) {
        *self = Counters { enabled: self.enabled, ..Default::default() };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stages_accumulate_only_while_running_and_off_reads_no_clock() {
        let mut c = Counters::default();
        c.start(Stage::Solve);
        std::thread::sleep(Duration::from_millis(2));
        c.pause(Stage::Solve);
        let t = c.time(Stage::Solve);
        assert!(t >= Duration::from_millis(2), "{t:?}");
        c.pause(Stage::Solve);
        assert_eq!(c.time(Stage::Solve), t, "a paused timer does not move");
        assert_eq!(c.time(Stage::Loads), Duration::ZERO);
        assert_eq!(c.total(), t);
        let mut off = Counters::off();
        off.start(Stage::Solve);
        std::thread::sleep(Duration::from_millis(1));
        off.pause(Stage::Solve);
        assert_eq!(off.total(), Duration::ZERO);
        c.reset();
        assert_eq!(c.total(), Duration::ZERO);
        assert!(c.enabled);
    }
}
