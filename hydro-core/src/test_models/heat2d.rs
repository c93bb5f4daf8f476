//! 2D heat equation on the unit square (SUNDIALS `idaHeat2D_bnd`).

use crate::dae::{DaeSystem, ResidualError};

/// u' = Δu on an m×m grid (interior), u = 0 on the boundary (algebraic).
#[derive(Clone, Debug)]
pub struct Heat2d {
    /// Grid points per side.
    pub m: usize,
}

impl Heat2d {
    /// Initial state as the SUNDIALS example sets it: u = 16x(1-x)y(1-y)
    /// everywhere and u' = Δu from it (so u' is consistent with u = 0 on the
    /// boundary), then the boundary values are spoilt to 0.1 with u' = 0 there,
    /// for the consistent initialisation to correct.
    pub fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        let m = self.m;
        let dx = 1.0 / (m as f64 - 1.0);
        let mut u = vec![0.0; m * m];
        for j in 0..m {
            for i in 0..m {
                let (x, y) = (i as f64 * dx, j as f64 * dx);
                u[j * m + i] = 16.0 * x * (1.0 - x) * y * (1.0 - y);
            }
        }
        let mut up = vec![0.0; m * m];
        let mut r = vec![0.0; m * m];
        let mut s = self.clone();
        let _ = s.residual(0.0, &u, &up, &mut r);
        for k in 0..m * m {
            if self.boundary(k % m, k / m) {
                u[k] = 0.1;
            } else {
                up[k] = -r[k];
            }
        }
        (u, up)
    }

    fn boundary(&self, i: usize, j: usize) -> bool {
        i == 0 || j == 0 || i == self.m - 1 || j == self.m - 1
    }

    fn coeff(&self) -> f64 {
        let dx = 1.0 / (self.m as f64 - 1.0);
        1.0 / (dx * dx)
    }
}

impl DaeSystem for Heat2d {
    fn len(&self) -> usize {
        self.m * self.m
    }

    fn residual(
        &mut self,
        _t: f64,
        u: &[f64],
        up: &[f64],
        r: &mut [f64],
    ) -> Result<(), ResidualError> {
        let m = self.m;
        let c = self.coeff();
        for j in 0..m {
            for i in 0..m {
                let k = j * m + i;
                r[k] = if self.boundary(i, j) {
                    u[k]
                } else {
                    up[k] - c * (u[k - 1] + u[k + 1] + u[k - m] + u[k + m] - 4.0 * u[k])
                };
            }
        }
        Ok(())
    }

    fn pattern(&self) -> Vec<(usize, usize)> {
        let m = self.m;
        let mut p = Vec::new();
        for j in 0..m {
            for i in 0..m {
                let k = j * m + i;
                p.push((k, k));
                if !self.boundary(i, j) {
                    p.extend([(k, k - 1), (k, k + 1), (k, k - m), (k, k + m)]);
                }
            }
        }
        p
    }

    fn jacobian(&mut self, _t: f64, _u: &[f64], _up: &[f64], cj: f64, v: &mut [f64]) {
        let m = self.m;
        let c = self.coeff();
        let mut n = 0;
        for j in 0..m {
            for i in 0..m {
                if self.boundary(i, j) {
                    v[n] = 1.0;
                    n += 1;
                } else {
                    v[n] = cj + 4.0 * c;
                    v[n + 1..n + 5].iter_mut().for_each(|x| *x = -c);
                    n += 5;
                }
            }
        }
    }

    fn differential(&self) -> Vec<bool> {
        (0..self.len())
            .map(|k| !self.boundary(k % self.m, k / self.m))
            .collect()
    }
}
