//! The integrator side of FAST v7's FixHSSBrTq: when the HSS brake would reverse the
//! generator in a discrete step, Solver asks for the generator-azimuth acceleration that makes
//! the HSS speed exactly zero at the end of the step, re-solves the equations of motion with
//! that acceleration prescribed, and finds the brake torque that produces it (which
//! [`super::ServoDyn::fix_hss_br_trq`] accepts or rejects). These two functions give the
//! prescribed acceleration for each integrator. Indices follow FAST's `IC` ring: `_1` is
//! `IC(1)`, the latest stored step, `_2`.. older ones.
#![allow(non_snake_case)]

/// Corrector (Adams-Moulton) case: the QD2(DOF_GeAz) at IC(NMX) that makes QD(DOF_GeAz,
/// IC(NMX)) zero, `(-QD_1/DT24 - 19 QD2_1 + 5 QD2_2 - QD2_3)/9`.
pub fn rqd_qd2_geaz_corrector(QD_1: f64, QD2_1: f64, QD2_2: f64, QD2_3: f64, DT24: f64) -> f64 {
    (-QD_1 / DT24 - 19.0 * QD2_1 + 5.0 * QD2_2 - QD2_3) / 9.0
}

/// Predictor (Adams-Bashforth) case, called after the IC ring has advanced: the QD2 at IC(1)
/// that makes the next predicted QD zero, `(-QD_1/DT24 + 59 QD2_2 - 37 QD2_3 + 9 QD2_4)/55`.
pub fn rqd_qd2_geaz_predictor(QD_1: f64, QD2_2: f64, QD2_3: f64, QD2_4: f64, DT24: f64) -> f64 {
    (-QD_1 / DT24 + 59.0 * QD2_2 - 37.0 * QD2_3 + 9.0 * QD2_4) / 55.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prescribed_accelerations_zero_the_speed() {
        let dt = 0.01;
        let dt24 = dt / 24.0;
        let (qd1, a1, a2, a3, a4) = (3.0, -50.0, -49.0, -48.5, -47.0);
        let a = rqd_qd2_geaz_corrector(qd1, a1, a2, a3, dt24);
        // Adams-Moulton: QD_new = QD_1 + DT24 (9 a + 19 a1 - 5 a2 + a3).
        assert!((qd1 + dt24 * (9.0 * a + 19.0 * a1 - 5.0 * a2 + a3)).abs() < 1e-12);
        let b = rqd_qd2_geaz_predictor(qd1, a2, a3, a4, dt24);
        // Adams-Bashforth with the prescribed newest acceleration b.
        assert!((qd1 + dt24 * (55.0 * b - 59.0 * a2 + 37.0 * a3 - 9.0 * a4)).abs() < 1e-12);
    }
}
