//! Cost of one AeroDyn step per blade element: `cargo bench --bench aero_step`.

use curvefast::aero::bench::{bench_aero_step, BenchCase};

fn main() {
    for case in [BenchCase::Equil, BenchCase::EquilSwept, BenchCase::DyninBeddoes] {
        for elements in [15, 30] {
            match bench_aero_step(case, elements, 2000) {
                Ok(r) => println!(
                    "{:<14} {:>3} elements/blade: {:>8.3} us/step wall, {:>7.1} ns/element wall, {} ns/element CPU (thrust {:.0} N)",
                    format!("{case:?}"),
                    elements,
                    r.seconds_per_step * 1e6,
                    r.seconds_per_element * 1e9,
                    r.cpu_seconds_per_element.map_or("n/a".to_string(), |c| format!("{:.1}", c * 1e9)),
                    r.final_thrust
                ),
                Err(e) => eprintln!("{case:?}: {e}"),
            }
        }
    }
}
