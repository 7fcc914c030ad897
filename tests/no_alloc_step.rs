//! Nothing is allocated per time step (issue 14): the benchmark decks (CertTest 13, 15, 17)
//! are stepped through `Simulation::step` (FAST's TimeMarch loop body: Solver, RtHS,
//! AD_CalculateLoads, the controllers) after a warm-up, and a counting global allocator
//! counts every allocation made on the stepping thread.
//!
//! Steps without an output row must allocate nothing. Output steps are held to
//! [`OUTPUT_STEP_ALLOCS`]: CalcOuts still builds the node accelerations of each blade and of
//! the tower in fresh vectors (one per blade and one for the tower).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::PathBuf;

use curvefast::output::calcouts::AllOuts;
use curvefast::sim::OutputSink;

/// Counts the allocations (alloc, alloc_zeroed, realloc) of the current thread.
struct Counting;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: during thread teardown the counter may be gone; such allocations are not ours.
    let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
}

fn allocs() -> u64 {
    ALLOCS.with(|c| c.get())
}

// SAFETY: GlobalAlloc is an unsafe trait by definition; every call is forwarded unchanged to
// the system allocator, which upholds its contract; the counter is a const-initialised
// thread-local Cell without a destructor, so counting never allocates or re-enters.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// An output sink that keeps nothing (the rows' formatting is the `.out` writer's business).
struct Discard;

impl OutputSink for Discard {
    fn row(&mut self, _time: f64, _outs: &AllOuts) -> curvefast::Result<()> {
        Ok(())
    }
}

/// Steps `deck` `warmup` steps, then `n` steps counting allocations; returns the allocations
/// of the steps without and with an output row.
fn step_allocations(deck: &str, warmup: usize, n: usize) -> (u64, u64, usize) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest").join(deck);
    let mut deck = curvefast::input::deck::Deck::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    // Rows from the start, so that output steps are among the counted ones.
    deck.primary.TStart = 0.0;
    let run = curvefast::sim::prepare::prepare_deck(deck, &Default::default(), None).unwrap();
    let (mut sim, mut forcing) = (run.sim, run.forcing);
    let mut sink = Discard;
    for _ in 0..warmup {
        sim.step(&mut forcing, &mut sink).unwrap();
    }
    let (mut quiet, mut output, mut output_steps) = (0, 0, 0);
    for _ in 0..n {
        let rows = sim.rows_written();
        let before = allocs();
        sim.step(&mut forcing, &mut sink).unwrap();
        let used = allocs() - before;
        if sim.rows_written() > rows {
            output += used;
            output_steps += 1;
        } else {
            quiet += used;
        }
    }
    (quiet, output, output_steps)
}

/// Allocations allowed per output step: CalcOuts' per-blade and tower node accelerations.
const OUTPUT_STEP_ALLOCS: u64 = 4;

#[test]
fn benchmark_decks_allocate_nothing_per_step() {
    for deck in ["Test13.fst", "Test15.fst", "Test17.fst"] {
        let (quiet, output, output_steps) = step_allocations(deck, 20, 400);
        eprintln!("{deck}: {quiet} allocations in steps without output, {output} in {output_steps} output steps");
        assert!(output_steps > 0, "{deck}: no output step among the counted steps");
        assert_eq!(quiet, 0, "{deck}: steps without an output row allocated {quiet} times");
        assert!(
            output <= OUTPUT_STEP_ALLOCS * output_steps as u64,
            "{deck}: output steps (CalcOuts) allocated {output} times in {output_steps} steps (at most {OUTPUT_STEP_ALLOCS} each allowed)"
        );
    }
}
