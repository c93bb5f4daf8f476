//! ROBER in DAE form (SUNDIALS `idaRoberts_dns`).

use crate::dae::{DaeSystem, ResidualError};

/// y1' = -0.04 y1 + 1e4 y2 y3, y2' = 0.04 y1 - 1e4 y2 y3 - 3e7 y2², 0 = y1 + y2 + y3 - 1,
/// with roots g = (y1 - 1e-4, y3 - 0.01).
#[derive(Clone, Debug, Default)]
pub struct Roberts;

impl Roberts {
    /// The consistent initial state (y, y').
    pub fn initial() -> ([f64; 3], [f64; 3]) {
        ([1.0, 0.0, 0.0], [-0.04, 0.04, 0.0])
    }
}

impl DaeSystem for Roberts {
    fn len(&self) -> usize {
        3
    }

    fn residual(
        &mut self,
        _t: f64,
        y: &[f64],
        yp: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        r[0] = -0.04 * y[0] + 1e4 * y[1] * y[2] - yp[0];
        r[1] = -r[0] - 3e7 * y[1] * y[1] - yp[0] - yp[1];
        r[2] = y[0] + y[1] + y[2] - 1.0;
        Ok(())
    }

    fn pattern(&self) -> Vec<(usize, usize)> {
        (0..3).flat_map(|r| (0..3).map(move |c| (r, c))).collect()
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], _yp: &[f64], cj: f64, v: &mut [f64]) {
        v.copy_from_slice(&[
            -0.04 - cj,
            1e4 * y[2],
            1e4 * y[1],
            0.04,
            -1e4 * y[2] - 6e7 * y[1] - cj,
            -1e4 * y[1],
            1.0,
            1.0,
            1.0,
        ]);
    }

    fn differential(&self) -> Vec<bool> {
        vec![true, true, false]
    }

    fn n_roots(&self) -> usize {
        2
    }

    fn roots(&mut self, _t: f64, y: &[f64], _yp: &[f64], g: &mut [f64]) {
        g[0] = y[0] - 1e-4;
        g[1] = y[2] - 0.01;
    }
}
