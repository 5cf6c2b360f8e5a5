//! Kalker's FASTSIM: the simplified theory of rolling contact on an elliptic Hertz patch, with
//! the local slip per cell that the wear model needs.
//!
//! # Model (`docs/contact.md`; J.J. Kalker, "A fast algorithm for the simplified theory of
//! rolling contact", Vehicle System Dynamics 11 (1982) 1-13)
//! The surface displacement is `u = L p` with the flexibilities (from Kalker's linear-theory
//! coefficients of [`super::kalker::coefficients`] and the combined shear modulus `G`)
//!
//! ```text
//! L_x = 8 a / (3 G C11),  L_y = 8 a / (3 G C22),  L_phi = pi a sqrt(a/b) / (4 G C23)
//! ```
//!
//! so that the three linear-theory forces `F_x = -G a b C11 xi_x`,
//! `F_y = -G a b (C22 xi_y + sqrt(a b) C23 phi)` are reproduced for small creepage. Material
//! enters the patch at the leading edge `x = +a_j` (traction free) and moves towards `-x`. Along a
//! strip at lateral position `y`, over a step `h` from `x` to `x' = x - h`:
//!
//! ```text
//! p_x(x') = p_x(x) - (xi_x / L_x - phi y / L_phi) h
//! p_y(x') = p_y(x) - (xi_y / L_y + phi (x + x') / (2 L_phi)) h
//! ```
//!
//! (the spin term is integrated exactly over the step). The traction bound is Coulomb friction
//! on the parabolic pressure of the simplified theory, `mu p3`,
//! `p3(x, y) = p_max (1 - x^2/a^2 - y^2/b^2)`. If `|p| <= mu p3` the cell sticks (local slip 0);
//! otherwise the traction is scaled back onto the bound, `p_s = p mu p3 / |p|`, and the local slip
//! (per unit rolling distance, i.e. a creepage, wheel minus rail, in the patch axes) is
//!
//! ```text
//! w_x = (L_x / h) (p_sx - p_x),   w_y = (L_y / h) (p_sy - p_y)
//! ```
//!
//! i.e. `w = xi' + L (p_i - p_{i-1}) / h` with `xi'_x = xi_x - phi y L_x / L_phi`,
//! `xi'_y = xi_y + phi x L_y / L_phi`: the creepage plus the elastic contribution `L dp/dx`.
//! **Note:** because the spin has its own flexibility, in full sliding this tends to
//! `(xi_x - phi y L_x/L_phi, xi_y + phi x L_y/L_phi)`, not to the rigid slip
//! `(xi_x - phi y, xi_y + phi x)`; with `L_x/L_phi = 32 C23 / (3 pi C11 sqrt(a/b))` (1.2 for a = b)
//! the spin part of the wear slip
//! is scaled accordingly. This is the spec's formula, kept as written (see the report; CONTACT
//! blends the three flexibilities into one at large creepage for this reason). The bounded
//! traction is carried to the next
//! cell. Forces and the spin moment about `n` are sums over cells of traction times cell area:
//! `F_x = sum p_x dA`, `F_y = sum p_y dA`, `M_z = sum (x p_y - y p_x) dA`. Tractions, forces and
//! moment are those acting on the wheel (they oppose the creepage).
//!
//! # Discretisation
//! `ny` strips of equal width `dy = 2b/ny` centred at `y_j = -b + (j + 1/2) dy`; strip `j` has the
//! half-length `a_j = a sqrt(1 - (y_j/b)^2)` and `nx` cells of length `dx_j = 2 a_j / nx`, cell `i`
//! (from the leading edge) centred at `x_i = a_j - (i + 1/2) dx_j`. Tractions, bounds and slips are
//! evaluated at the **cell centres**: the first step from the leading edge is half a cell
//! (`h = dx_j/2`), the others a full cell (`h = dx_j`). This is the midpoint rule for the force
//! sums, exact for the linear traction of pure `xi_x`, `xi_y` along each strip; evaluating at the
//! rear node of each cell instead would bias the linear-regime force by `+1/nx` (5 % at nx = 20).
//!
//! **Pressure normalisation (a deliberate, documented deviation of O(1/n^2)):** the peak
//! `p_max` is chosen so that the cell sum of `p3 dA` equals the normal force exactly, instead of
//! the continuous `2 N / (pi a b)` (whose midpoint sum over-estimates N by about `1/(2 nx^2)`).
//! The saturated force is then exactly `mu N` and the bound `|F| <= mu N` holds on every grid.
//! The factor depends only on (nx, ny) and is computed once in [`Fastsim::new`].
//!
//! # Accuracy (tested in `tests/contact_mechanics.rs`)
//! - Linear regime (|xi| ~ 1e-5, no cell slips): `F_x` (C11), `F_y` from `xi_y` (C22) and from
//!   spin (C23) equal Kalker's linear theory up to the grid error (< 0.2 % on the default grid).
//! - The spin moment is FASTSIM's, not Kalker's: `M_z(xi_y) = (3 pi/32) G a^2 b C22 xi_y`, i.e.
//!   `(3 pi/32) sqrt(a/b) C22/C23` times the linear theory's `G (ab)^(3/2) C23 xi_y`
//!   (measured 0.56 / 0.73 / 0.81 for a/b = 0.2 / 1 / 5); C33 is not used.
//! - Saturation: `|F| <= mu N` always; `|F| = mu N` (round-off) in full sliding without spin.
//!
//! # Grid
//! Default [`DEFAULT_NX`] x [`DEFAULT_NY`] = 50 x 16, chosen by the convergence study in
//! `tests/contact_mechanics.rs::fastsim_default_grid_converged`: total tangential force within
//! 1 % of a 200 x 200 grid over creepages 1e-5..1e-1 with spin up to 2 1/m and a/b 0.2..5.
//! Measured worst |dF|/|F|: 20 x 20: 2.2 %, 40 x 20: 1.03 %, **50 x 16: 0.78 %**, 60 x 20: 0.61 %,
//! 80 x 20: 0.40 %. The error is dominated by the cells along x (first order in 1/nx where
//! strong spin turns the traction direction inside the slip zone; the linear regime is
//! second order), so the cells go along x; 16 strips give ~0.6 mm lateral resolution on a
//! typical 10 mm wide patch for the wear distribution.
//!
//! No allocation in [`Fastsim::solve`]: all buffers are sized in [`Fastsim::new`]. Where the
//! processor has AVX (x86-64, detected at run time) the cell loop runs on vectors of four strips
//! (`fastsim_avx`), bit for bit the scalar loop's result (tested), so every machine gives the same
//! numbers. [`Fastsim::solve_forces`] and [`Fastsim::solve_single`] (without and with the
//! field: the coupled simulation's creep forces and wear field) run the cell loop in single
//! precision, eight strips per vector, with the strip constants and sums in double: forces
//! within 1.4e-7 of the largest force component of [`Fastsim::solve`]'s, tractions within
//! 3.2e-7 of `mu p_max` (tested), bit for bit the same with and without AVX.

use super::creepage::Creepage;
use super::kalker;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Default cells per strip along the rolling direction (convergence study, module docs).
pub const DEFAULT_NX: usize = 50;
/// Default number of strips across (convergence study and wear resolution, module docs).
pub const DEFAULT_NY: usize = 16;

/// The FASTSIM solution of one contact patch: total forces and the per-cell field handed to the
/// wear model. Buffers are allocated once for the largest grid and reused (no allocation per
/// call).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PatchSolution {
    /// Cells per strip along the rolling direction, and number of strips across.
    pub nx: usize,
    pub ny: usize,
    /// Semi-axes (m): a along rolling (t_x), b across (t_y).
    pub a: f64,
    pub b: f64,
    /// Strip width (m).
    pub dy: f64,
    /// Lateral coordinate of each strip centre along t_y (m), len ny.
    pub strip_y: Vec<f64>,
    /// Cell length along the rolling direction in each strip (m), len ny.
    pub strip_dx: Vec<f64>,
    /// Per cell, index `j * nx + i` (strip j, cell i counted from the leading edge):
    /// tangential traction on the wheel (Pa) along t_x and t_y ...
    pub px: Vec<f64>,
    pub py: Vec<f64>,
    /// ... and local slip (dimensionless, per unit rolling distance; zero where the cell sticks).
    pub sx: Vec<f64>,
    pub sy: Vec<f64>,
    /// Total creep forces on the wheel (N) along t_x, t_y and spin moment about n (N m).
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
    /// True after [`Fastsim::solve_forces`]: the per-cell arrays are not this solution's.
    #[serde(default)]
    pub forces_only: bool,
}

impl PatchSolution {
    /// Longitudinal centre of cell `i` of strip `j` (m), `x_i = a_j - (i + 1/2) dx_j`.
    #[inline]
    pub fn cell_x(&self, j: usize, i: usize) -> f64 {
        let dx = self.strip_dx[j];
        0.5 * dx * self.nx as f64 - (i as f64 + 0.5) * dx
    }
}

/// FASTSIM solver holding the preallocated [`PatchSolution`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fastsim {
    sol: PatchSolution,
    /// Cell sum of the normalised pressure shape `(1 - u^2 - v^2)` over the unit disc grid
    /// (`pi/2` in the continuum); `p_max = N / (a b shape_sum)`.
    shape_sum: f64,
    /// Flexibilities of the last solve (m/Pa, m/Pa, 1/Pa).
    flex: [f64; 3],
    /// Number of slipping cells in the last solve.
    slip_cells: usize,
    /// Peak normal pressure `p_max` (Pa) of the last solve (discretely normalised, see docs).
    p_max: f64,
    /// Use the AVX cell loop where the processor has AVX (bit-identical; off only to test).
    #[serde(skip, default = "simd_default")]
    simd: bool,
}

fn simd_default() -> bool {
    true
}

impl Fastsim {
    /// A solver for `nx` cells per strip and `ny` strips (each at least 1).
    pub fn new(nx: usize, ny: usize) -> Self {
        let nx = nx.max(1);
        let ny = ny.max(1);
        let n = nx * ny;
        // Discrete integral of the pressure shape on the unit circle with the same cells.
        let dv = 2.0 / ny as f64;
        let mut shape_sum = 0.0;
        for j in 0..ny {
            let v = -1.0 + (j as f64 + 0.5) * dv;
            let ey = 1.0 - v * v;
            let aj = ey.sqrt();
            let du = 2.0 * aj / nx as f64;
            let mut strip = 0.0;
            for i in 0..nx {
                let u = aj - (i as f64 + 0.5) * du;
                strip += ey - u * u;
            }
            shape_sum += strip * du * dv;
        }
        Self {
            sol: PatchSolution {
                nx,
                ny,
                a: 0.0,
                b: 0.0,
                dy: 0.0,
                strip_y: vec![0.0; ny],
                strip_dx: vec![0.0; ny],
                px: vec![0.0; n],
                py: vec![0.0; n],
                sx: vec![0.0; n],
                sy: vec![0.0; n],
                fx: 0.0,
                fy: 0.0,
                mz: 0.0,
                forces_only: false,
            },
            shape_sum,
            flex: [0.0; 3],
            slip_cells: 0,
            p_max: 0.0,
            simd: true,
        }
    }

    /// Turns the AVX cell loop off (`false`) or back on; the results are bit for bit the same
    /// (for the tests that show it).
    pub fn set_simd(&mut self, on: bool) {
        self.simd = on;
    }

    /// Grid size `(nx, ny)`.
    pub fn grid(&self) -> (usize, usize) {
        (self.sol.nx, self.sol.ny)
    }

    /// The last solution.
    pub fn solution(&self) -> &PatchSolution {
        &self.sol
    }

    /// Flexibilities `(L_x, L_y, L_phi)` of the last solve (m/Pa, m/Pa, 1/Pa).
    pub fn flexibilities(&self) -> (f64, f64, f64) {
        (self.flex[0], self.flex[1], self.flex[2])
    }

    /// Number of slipping cells in the last solve.
    pub fn slip_cells(&self) -> usize {
        self.slip_cells
    }

    /// Normal pressure (Pa) of the last solve at cell `i` of strip `j`,
    /// `p_max (1 - x_i^2/a^2 - y_j^2/b^2)` with the discretely normalised `p_max` (the cell sum
    /// of pressure times area equals the normal force). Zero outside the grid or without contact.
    pub fn normal_pressure(&self, j: usize, i: usize) -> f64 {
        let s = &self.sol;
        if j >= s.ny || i >= s.nx || s.a <= 0.0 || s.b <= 0.0 || self.p_max <= 0.0 {
            return 0.0;
        }
        let x = s.cell_x(j, i);
        let y = s.strip_y[j];
        self.p_max * (1.0 - (x / s.a).powi(2) - (y / s.b).powi(2))
    }

    /// Zeroes the solution (no contact), keeping the grid.
    fn clear(&mut self, a: f64, b: f64) {
        let s = &mut self.sol;
        s.a = a;
        s.b = b;
        s.dy = 0.0;
        s.strip_y.fill(0.0);
        s.strip_dx.fill(0.0);
        s.px.fill(0.0);
        s.py.fill(0.0);
        s.sx.fill(0.0);
        s.sy.fill(0.0);
        s.fx = 0.0;
        s.fy = 0.0;
        s.mz = 0.0;
        s.forces_only = false;
        self.flex = [0.0; 3];
        self.slip_cells = 0;
        self.p_max = 0.0;
    }

    /// Solves one patch with semi-axes `a` (rolling) and `b` (lateral) in m, creepages `creep`,
    /// normal force `normal_force` (N), friction coefficient `mu`, combined shear modulus
    /// `g_shear` (Pa) and Poisson ratio `nu`. No allocation. Degenerate input (non-positive or
    /// non-finite semi-axes, load or modulus, non-finite creepage) gives the zero solution.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        a: f64,
        b: f64,
        creep: &Creepage,
        normal_force: f64,
        mu: f64,
        g_shear: f64,
        nu: f64,
    ) -> &PatchSolution {
        self.solve_impl(a, b, creep, normal_force, mu, g_shear, nu, Loop::Double)
    }

    /// [`Fastsim::solve`] for the total forces only: the same integration with the cell loop in
    /// single precision (eight strips per AVX vector; the constants, the strip sums and the
    /// totals in double precision), without the per-cell tractions and slips (the wear model's
    /// field; `PatchSolution::forces_only` is set and the cell arrays are left as they were).
    /// The forces are within a few 1e-7 of [`Fastsim::solve`]'s (the relative rounding of 50
    /// single-precision cells; tests), bit for bit the same with and without AVX. The coupled
    /// simulation takes every step's creep forces from here, so they do not depend on when the
    /// wear is sampled.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_forces(
        &mut self,
        a: f64,
        b: f64,
        creep: &Creepage,
        normal_force: f64,
        mu: f64,
        g_shear: f64,
        nu: f64,
    ) -> &PatchSolution {
        self.solve_impl(
            a,
            b,
            creep,
            normal_force,
            mu,
            g_shear,
            nu,
            Loop::SingleForces,
        )
    }

    /// [`Fastsim::solve_forces`] with the per-cell field (tractions and slips, stored in double
    /// precision from the single-precision loop): the forces bit for bit those of
    /// [`Fastsim::solve_forces`], the field within the single-precision rounding of
    /// [`Fastsim::solve`]'s (tests). The coupled simulation's solve in the steps that sample the
    /// wear, so that every step's forces come from the same loop.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_single(
        &mut self,
        a: f64,
        b: f64,
        creep: &Creepage,
        normal_force: f64,
        mu: f64,
        g_shear: f64,
        nu: f64,
    ) -> &PatchSolution {
        self.solve_impl(
            a,
            b,
            creep,
            normal_force,
            mu,
            g_shear,
            nu,
            Loop::SingleField,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn solve_impl(
        &mut self,
        a: f64,
        b: f64,
        creep: &Creepage,
        normal_force: f64,
        mu: f64,
        g_shear: f64,
        nu: f64,
        mode: Loop,
    ) -> &PatchSolution {
        let valid = a > 0.0
            && b > 0.0
            && a.is_finite()
            && b.is_finite()
            && normal_force > 0.0
            && normal_force.is_finite()
            && g_shear > 0.0
            && g_shear.is_finite()
            && creep.xi_x.is_finite()
            && creep.xi_y.is_finite()
            && creep.phi.is_finite()
            && mu.is_finite();
        if !valid {
            self.clear(a.max(0.0), b.max(0.0));
            return &self.sol;
        }
        let mu = mu.max(0.0);
        let (c11, c22, c23) = kalker::coefficients(a, b, nu);
        let lx = 8.0 * a / (3.0 * g_shear * c11);
        let ly = 8.0 * a / (3.0 * g_shear * c22);
        let lphi = PI * a * (a / b).sqrt() / (4.0 * g_shear * c23);
        if !(lx > 0.0 && ly > 0.0 && lphi > 0.0 && lx.is_finite() && ly.is_finite()) {
            // Only reachable with a Poisson ratio far outside 0..0.5 (Kalker's rule breaks).
            self.clear(a, b);
            return &self.sol;
        }
        self.flex = [lx, ly, lphi];
        self.p_max = normal_force / (a * b * self.shape_sum);

        let k = PatchConsts {
            a,
            b,
            ny: self.sol.ny,
            lx,
            ly,
            rate_y: creep.xi_y / ly,
            spin: creep.phi / lphi,
            rate_x0: creep.xi_x / lx,
            mu_pmax: mu * self.p_max,
            inv_a2: 1.0 / (a * a),
        };
        let ny = self.sol.ny;
        let s = &mut self.sol;
        s.a = a;
        s.b = b;
        s.dy = (2.0 / ny as f64) * b; // as used for the cell areas
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        let mut slip_cells = 0;
        let mut j = 0;
        let simd = self.simd && simd_available();
        // Strips are independent: eight (AVX) or four at a time keep the long-latency slip
        // arithmetic (square root, division) of independent strips in flight together. The
        // result per strip does not depend on the grouping (same operations in the same order),
        // and the totals are summed in strip order.
        while j < ny {
            let mut sums = [[0.0; 4]; 16];
            let n_here = if mode != Loop::Double {
                // single precision: sixteen or eight strips at a time, with or without AVX
                // (the grouping does not change a strip's result)
                if j + 16 <= ny {
                    16
                } else if j + 8 <= ny {
                    8
                } else {
                    1
                }
            } else if simd && j + 8 <= ny {
                8
            } else if j + 4 <= ny {
                4
            } else {
                1
            };
            match (n_here, mode) {
                (16, Loop::SingleForces) => sums = strips_f32::<16, false>(s, j, &k, simd),
                (16, Loop::SingleField) => sums = strips_f32::<16, true>(s, j, &k, simd),
                (8, Loop::SingleForces) => {
                    sums[..8].copy_from_slice(&strips_f32::<8, false>(s, j, &k, simd))
                }
                (8, Loop::SingleField) => {
                    sums[..8].copy_from_slice(&strips_f32::<8, true>(s, j, &k, simd))
                }
                (_, Loop::SingleForces) => sums[0] = strips_f32::<1, false>(s, j, &k, false)[0],
                (_, Loop::SingleField) => sums[0] = strips_f32::<1, true>(s, j, &k, false)[0],
                (8, Loop::Double) => sums[..8].copy_from_slice(&strips::<8>(s, j, &k, simd)),
                (4, Loop::Double) => sums[..4].copy_from_slice(&strips::<4>(s, j, &k, simd)),
                (_, Loop::Double) => sums[0] = strips::<1>(s, j, &k, false)[0],
            }
            for t in sums.iter().take(n_here) {
                fx += t[0];
                fy += t[1];
                mz += t[2];
                slip_cells += t[3] as usize;
            }
            j += n_here;
        }
        s.fx = fx;
        s.fy = fy;
        s.mz = mz;
        s.forces_only = mode == Loop::SingleForces;
        self.slip_cells = slip_cells;
        &self.sol
    }
}

/// Which cell loop a solve runs: double precision with the per-cell field ([`Fastsim::solve`]),
/// single precision for the forces only ([`Fastsim::solve_forces`]) or with the field
/// ([`Fastsim::solve_single`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Loop {
    Double,
    SingleForces,
    SingleField,
}

/// Per-solve constants shared by all strips.
pub(super) struct PatchConsts {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) ny: usize,
    pub(super) lx: f64,
    pub(super) ly: f64,
    /// `xi_y / L_y`, `phi / L_phi`, `xi_x / L_x`.
    pub(super) rate_y: f64,
    pub(super) spin: f64,
    pub(super) rate_x0: f64,
    /// `mu p_max` and `1 / a^2`.
    pub(super) mu_pmax: f64,
    pub(super) inv_a2: f64,
}

/// Integrates `L` strips `j0 .. j0 + L` (see the module docs), writing their cells into `s`;
/// returns per strip `[F_x, F_y, M_z, slipping cells]`. With `simd` (AVX present, `L` = 4 or 8)
/// the cell loop runs on the strips as one or two AVX vectors: the same operations in the same
/// order, bit for bit the scalar result (tested).
#[inline(always)]
fn strips<const L: usize>(
    s: &mut PatchSolution,
    j0: usize,
    k: &PatchConsts,
    simd: bool,
) -> [[f64; 4]; L] {
    let lanes = strip_lanes::<L>(s, j0, k);
    let dy = (2.0 / k.ny as f64) * k.b;
    let c = k.cell();
    let mut acc = [[0.0; 4]; L];
    #[cfg(target_arch = "x86_64")]
    if simd && (L == 4 || L == 8) {
        // SAFETY: `simd` is only set where AVX was detected at run time (`simd_available`).
        let sums = unsafe { super::fastsim_avx::cells::<L>(s, j0, &c, &lanes) };
        return scale_sums(sums, &lanes.dx, dy);
    }
    let _ = simd;
    cells::<f64, L, true>(s, j0, &c, &lanes, &mut acc);
    scale_sums(acc, &lanes.dx, dy)
}

/// The per-strip constants of strips `j0 .. j0 + L` (double precision), written into `s`'s
/// strip arrays as well.
#[inline(always)]
fn strip_lanes<const L: usize>(s: &mut PatchSolution, j0: usize, k: &PatchConsts) -> Lanes<f64, L> {
    let nx = s.nx;
    let dv = 2.0 / k.ny as f64;
    let mut lanes = Lanes {
        y: [0.0; L],
        ey: [0.0; L],
        aj: [0.0; L],
        dx: [0.0; L],
        rate_x: [0.0; L],
    };
    for l in 0..L {
        let v = -1.0 + ((j0 + l) as f64 + 0.5) * dv;
        lanes.y[l] = v * k.b;
        lanes.ey[l] = 1.0 - v * v;
        lanes.aj[l] = k.a * lanes.ey[l].sqrt();
        lanes.dx[l] = 2.0 * lanes.aj[l] / nx as f64;
        lanes.rate_x[l] = k.rate_x0 - k.spin * lanes.y[l];
        s.strip_y[j0 + l] = lanes.y[l];
        s.strip_dx[j0 + l] = lanes.dx[l];
    }
    lanes
}

/// [`strips`] for the forces only, the cell loop in single precision ([`Fastsim::solve_forces`]):
/// the double-precision strip constants rounded once to single, the cell sums of each strip
/// accumulated in single and scaled by the cell area in double. With `simd` (AVX present, `L` =
/// 8 or 16) on one or two vectors of eight strips, bit for bit the scalar loop.
#[inline(always)]
fn strips_f32<const L: usize, const FIELD: bool>(
    s: &mut PatchSolution,
    j0: usize,
    k: &PatchConsts,
    simd: bool,
) -> [[f64; 4]; L] {
    let lanes = strip_lanes::<L>(s, j0, k);
    let dy = (2.0 / k.ny as f64) * k.b;
    let single = |v: &[f64; L]| v.map(|x| x as f32);
    let lanes32 = Lanes {
        y: single(&lanes.y),
        ey: single(&lanes.ey),
        aj: single(&lanes.aj),
        dx: single(&lanes.dx),
        rate_x: single(&lanes.rate_x),
    };
    let k32 = CellConsts {
        rate_y: k.rate_y as f32,
        spin_half: (k.spin * 0.5) as f32,
        mu_pmax: k.mu_pmax as f32,
        inv_a2: k.inv_a2 as f32,
        lx: k.lx as f32,
        ly: k.ly as f32,
    };
    let mut sums = [[0.0f32; 4]; L];
    #[cfg(target_arch = "x86_64")]
    if simd && (L == 8 || L == 16) {
        // SAFETY: `simd` is only set where AVX was detected at run time (`simd_available`).
        sums = unsafe { super::fastsim_avx::cells_f32::<L, FIELD>(s, j0, &k32, &lanes32) };
    } else {
        cells::<f32, L, FIELD>(s, j0, &k32, &lanes32, &mut sums);
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = simd;
        cells::<f32, L, FIELD>(s, j0, &k32, &lanes32, &mut sums);
    }
    scale_sums(sums.map(|t| t.map(f64::from)), &lanes.dx, dy)
}

/// The constants of a cell loop in its type `T`: `xi_y / L_y`, `phi / (2 L_phi)`, `mu p_max`,
/// `1 / a^2` and the flexibilities `L_x`, `L_y`.
pub(super) struct CellConsts<T> {
    pub(super) rate_y: T,
    pub(super) spin_half: T,
    pub(super) mu_pmax: T,
    pub(super) inv_a2: T,
    pub(super) lx: T,
    pub(super) ly: T,
}

impl PatchConsts {
    /// The cell loop's constants in double precision.
    fn cell(&self) -> CellConsts<f64> {
        CellConsts {
            rate_y: self.rate_y,
            spin_half: self.spin * 0.5,
            mu_pmax: self.mu_pmax,
            inv_a2: self.inv_a2,
            lx: self.lx,
            ly: self.ly,
        }
    }
}

/// The floating-point type of a cell loop: `f64` ([`Fastsim::solve`]) or `f32`
/// ([`Fastsim::solve_forces`], [`Fastsim::solve_single`]).
pub(super) trait CellFloat:
    Copy
    + PartialOrd
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + std::ops::AddAssign
{
    const ZERO: Self;
    const HALF: Self;
    const ONE: Self;
    fn sqrt(self) -> Self;
    /// `i as Self`.
    fn of_index(i: usize) -> Self;
    fn to_f64(self) -> f64;
}

/// [`CellFloat`] for a primitive float type.
macro_rules! cell_float {
    ($t:ty) => {
        impl CellFloat for $t {
            const ZERO: Self = 0.0;
            const HALF: Self = 0.5;
            const ONE: Self = 1.0;
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn of_index(i: usize) -> Self {
                i as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
        }
    };
}
cell_float!(f64);
cell_float!(f32);

/// The cell loop of `L` strips (scalar, in `T`; the AVX loops perform the same operations in
/// the same order): `[sum p_x, sum p_y, sum (x p_y - y p_x), slipping cells]` per strip into
/// `acc`, and with `FIELD` the cell tractions and slips into `s` (as double).
#[inline(always)]
fn cells<T: CellFloat, const L: usize, const FIELD: bool>(
    s: &mut PatchSolution,
    j0: usize,
    k: &CellConsts<T>,
    lanes: &Lanes<T, L>,
    acc: &mut [[T; 4]; L],
) {
    let nx = s.nx;
    let Lanes {
        y,
        ey,
        aj,
        dx,
        rate_x,
    } = lanes;
    let mut x = *aj;
    let mut px = [T::ZERO; L];
    let mut py = [T::ZERO; L];
    for i in 0..nx {
        let fi = T::of_index(i) + T::HALF;
        for l in 0..L {
            let xn = aj[l] - fi * dx[l];
            let h = x[l] - xn;
            let mut qx = px[l] - rate_x[l] * h;
            let mut qy = py[l] - (k.rate_y + k.spin_half * (x[l] + xn)) * h;
            let bound = k.mu_pmax * (ey[l] - xn * xn * k.inv_a2);
            let t2 = qx * qx + qy * qy;
            let idx = (j0 + l) * nx + i;
            if t2 > bound * bound {
                let f = bound / t2.sqrt();
                let (psx, psy) = (qx * f, qy * f);
                if FIELD {
                    s.sx[idx] = (k.lx / h * (psx - qx)).to_f64();
                    s.sy[idx] = (k.ly / h * (psy - qy)).to_f64();
                }
                qx = psx;
                qy = psy;
                acc[l][3] += T::ONE;
            } else if FIELD {
                s.sx[idx] = 0.0;
                s.sy[idx] = 0.0;
            }
            if FIELD {
                s.px[idx] = qx.to_f64();
                s.py[idx] = qy.to_f64();
            }
            acc[l][0] += qx;
            acc[l][1] += qy;
            acc[l][2] += xn * qy - y[l] * qx;
            px[l] = qx;
            py[l] = qy;
            x[l] = xn;
        }
    }
}

/// True where the AVX cell loop can run (x86-64 with AVX, detected once by `std`).
#[inline]
fn simd_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Per-strip constants of a group of `L` strips: centre `y`, `1 - (y/b)^2`, half-length
/// `a_j`, cell length and `xi_x / L_x - phi y / L_phi`.
pub(super) struct Lanes<T, const L: usize> {
    pub(super) y: [T; L],
    pub(super) ey: [T; L],
    pub(super) aj: [T; L],
    pub(super) dx: [T; L],
    pub(super) rate_x: [T; L],
}

/// Multiplies the cell sums by the cell areas.
#[inline(always)]
fn scale_sums<const L: usize>(mut acc: [[f64; 4]; L], dx: &[f64; L], dy: f64) -> [[f64; 4]; L] {
    for l in 0..L {
        let da = dx[l] * dy;
        acc[l][0] *= da;
        acc[l][1] *= da;
        acc[l][2] *= da;
    }
    acc
}

impl Default for Fastsim {
    fn default() -> Self {
        Self::new(DEFAULT_NX, DEFAULT_NY)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_sum_tends_to_half_pi() {
        let f = Fastsim::new(400, 400);
        assert!((f.shape_sum - PI / 2.0).abs() < 1e-4);
    }

    #[test]
    fn degenerate_input_gives_zero() {
        let mut f = Fastsim::new(5, 5);
        let c = Creepage {
            xi_x: 0.01,
            xi_y: 0.0,
            phi: 0.0,
        };
        let s = f.solve(0.0, 0.005, &c, 1e5, 0.3, 8.2e10, 0.28);
        assert_eq!((s.fx, s.fy, s.mz), (0.0, 0.0, 0.0));
        let s = f.solve(0.005, 0.005, &c, -1.0, 0.3, 8.2e10, 0.28);
        assert_eq!((s.fx, s.fy, s.mz), (0.0, 0.0, 0.0));
        let s = f.solve(0.005, 0.005, &c, 1e5, 0.0, 8.2e10, 0.28);
        assert_eq!((s.fx, s.fy), (0.0, 0.0));
        assert!(s.sx.iter().all(|w| (w - 0.01).abs() < 1e-12));
    }

    #[test]
    fn normal_pressure_sums_to_load() {
        let mut f = Fastsim::new(13, 7);
        let c = Creepage::default();
        let (a, b) = (0.006, 0.004);
        f.solve(a, b, &c, 1e5, 0.3, 8.2e10, 0.28);
        let s = f.solution().clone();
        let mut total = 0.0;
        for j in 0..s.ny {
            for i in 0..s.nx {
                total += f.normal_pressure(j, i) * s.strip_dx[j] * s.dy;
            }
        }
        assert!((total - 1e5).abs() < 1e-9 * 1e5, "{total}");
        // Continuum peak 2N/(pi a b), discretely renormalised by O(1/n^2).
        let p0 = 2.0 * 1e5 / (PI * a * b);
        assert!((f.p_max / p0 - 1.0).abs() < 0.02);
    }

    #[test]
    fn cell_x_matches_layout() {
        let mut f = Fastsim::new(4, 3);
        let c = Creepage::default();
        let s = f.solve(0.006, 0.004, &c, 1e5, 0.3, 8.2e10, 0.28);
        let aj = 0.006 * (1.0 - (s.strip_y[0] / 0.004f64).powi(2)).sqrt();
        assert!((s.cell_x(0, 0) - (aj - 0.5 * s.strip_dx[0])).abs() < 1e-15);
    }
    /// The forces-only solve (single-precision cell loop) gives the forces of the full solve
    /// (double precision) within 1e-6 of the largest force component, `mu N` at saturation
    /// (measured at most 2e-7; stick, partial and full slip, with spin, several aspect ratios),
    /// its slipping cells within one per strip, and flags its missing field.
    #[test]
    fn forces_only_solve_gives_the_same_forces() {
        let mut full = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
        let mut lean = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
        let mut worst = 0.0f64;
        for &(a, b) in &[(0.006, 0.004), (0.002, 0.009), (0.008, 0.003)] {
            for &(xi_x, xi_y, phi) in &[
                (1e-5, 0.0, 0.0),
                (1e-3, -2e-3, 0.5),
                (-4e-3, 1e-3, -2.0),
                (0.05, 0.02, 1.3),
                (2e-4, 1e-4, 0.0),
            ] {
                let c = Creepage { xi_x, xi_y, phi };
                let f = full.solve(a, b, &c, 9e4, 0.35, 8.2e10, 0.28).clone();
                let l = lean.solve_forces(a, b, &c, 9e4, 0.35, 8.2e10, 0.28).clone();
                let scale = f.fx.abs().max(f.fy.abs());
                for (u, v) in [(f.fx, l.fx), (f.fy, l.fy)] {
                    worst = worst.max((u - v).abs() / scale);
                    assert!(
                        (u - v).abs() <= 1e-6 * scale,
                        "{a} {b} {c:?}: {u} against {v}"
                    );
                }
                let m_scale = f.mz.abs().max(scale * a);
                assert!((f.mz - l.mz).abs() <= 1e-6 * m_scale, "{c:?}: M_z");
                assert!(!f.forces_only && l.forces_only);
                let cells = full.slip_cells() as i64 - lean.slip_cells() as i64;
                assert!(
                    cells.unsigned_abs() as usize <= DEFAULT_NY,
                    "{c:?}: {cells}"
                );
            }
        }
        println!("largest difference of a force: {worst:.1e} of the largest component");
    }

    /// The single-precision solve with the field (the coupled simulation's in the steps that
    /// sample the wear) gives the forces of the force-only solve bit for bit, and the field of
    /// the double-precision solve within its rounding: tractions within 2e-6 of `mu p_max`
    /// (measured 3.2e-7), slips within 1e-4 of the patch's largest slip (measured 1.2e-5: a
    /// slip is a difference of two nearly equal tractions).
    #[test]
    fn single_precision_field_matches_the_double_precision_field() {
        let mut full = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
        let mut single = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
        let mut lean = Fastsim::new(DEFAULT_NX, DEFAULT_NY);
        let (mut worst_p, mut worst_s) = (0.0f64, 0.0f64);
        for &(a, b) in &[(0.006, 0.004), (0.002, 0.009), (0.008, 0.003)] {
            for &(xi_x, xi_y, phi) in &[
                (1e-3, -2e-3, 0.5),
                (-4e-3, 1e-3, -2.0),
                (0.05, 0.02, 1.3),
                (2e-4, 1e-4, 0.0),
            ] {
                let c = Creepage { xi_x, xi_y, phi };
                let f = full.solve(a, b, &c, 9e4, 0.35, 8.2e10, 0.28).clone();
                let g = single
                    .solve_single(a, b, &c, 9e4, 0.35, 8.2e10, 0.28)
                    .clone();
                let l = lean.solve_forces(a, b, &c, 9e4, 0.35, 8.2e10, 0.28).clone();
                let bits = |s: &PatchSolution| [s.fx, s.fy, s.mz].map(f64::to_bits);
                assert_eq!(bits(&g), bits(&l), "{c:?}: forces of the two single solves");
                assert!(!g.forces_only);
                let p_scale = 0.35 * full.p_max;
                let s_scale = f.sx.iter().chain(&f.sy).fold(0.0f64, |m, v| m.max(v.abs()));
                for i in 0..f.px.len() {
                    worst_p = worst_p
                        .max((f.px[i] - g.px[i]).abs().max((f.py[i] - g.py[i]).abs()) / p_scale);
                    if s_scale > 0.0 {
                        worst_s = worst_s.max(
                            (f.sx[i] - g.sx[i]).abs().max((f.sy[i] - g.sy[i]).abs()) / s_scale,
                        );
                    }
                }
            }
        }
        println!("single against double precision: tractions {worst_p:.1e}, slips {worst_s:.1e}");
        assert!(worst_p < 2e-6, "tractions {worst_p:e}");
        assert!(worst_s < 1e-4, "slips {worst_s:e}");
    }

    #[test]
    fn simd_cell_loop_is_bit_identical_to_the_scalar_loop() {
        // grids with and without a remainder strip; stick, partial slip and full sliding, with
        // and without spin, both signs, elongated patches
        let grids = [(50, 16), (7, 5), (20, 18), (1, 4), (9, 12)];
        let cases = [
            (6e-3, 5e-3, 1e-5, -2e-5, 0.0),
            (6e-3, 5e-3, 1e-3, 1e-3, 0.1),
            (3e-3, 9e-3, -2e-3, 5e-3, 1.0),
            (8e-3, 2e-3, -5e-3, 1e-2, -2.0),
            (6e-3, 5e-3, 2e-2, 3e-2, 0.0),
            (1e-3, 1.2e-2, 0.0, 0.0, 3.0),
        ];
        for (nx, ny) in grids {
            let mut fast = Fastsim::new(nx, ny);
            let mut plain = Fastsim::new(nx, ny);
            plain.set_simd(false);
            for &(a, b, xi_x, xi_y, phi) in &cases {
                let c = Creepage { xi_x, xi_y, phi };
                for mu in [0.0, 0.3] {
                    let f = fast.solve(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    let p = plain.solve(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    for (u, v) in [
                        (&f.px, &p.px),
                        (&f.py, &p.py),
                        (&f.sx, &p.sx),
                        (&f.sy, &p.sy),
                    ] {
                        assert_eq!(bits(u), bits(v), "cells differ: {nx}x{ny}, {a} {b} {c:?}");
                    }
                    assert_eq!(
                        bits(&[f.fx, f.fy, f.mz]),
                        bits(&[p.fx, p.fy, p.mz]),
                        "forces differ: {nx}x{ny}, {c:?}"
                    );
                    assert_eq!(fast.slip_cells(), plain.slip_cells());
                    // the single-precision loop: AVX bit for bit the scalar loop
                    let lf = fast.solve_forces(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    let lp = plain.solve_forces(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    assert_eq!(bits(&[lf.fx, lf.fy, lf.mz]), bits(&[lp.fx, lp.fy, lp.mz]));
                    assert_eq!(fast.slip_cells(), plain.slip_cells());
                    let sf = fast.solve_single(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    let sp = plain.solve_single(a, b, &c, 1e5, mu, 8.2e10, 0.28).clone();
                    for (u, v) in [
                        (&sf.px, &sp.px),
                        (&sf.py, &sp.py),
                        (&sf.sx, &sp.sx),
                        (&sf.sy, &sp.sy),
                    ] {
                        assert_eq!(bits(u), bits(v), "single cells: {nx}x{ny}, {c:?}");
                    }
                    assert_eq!(bits(&[sf.fx, sf.fy, sf.mz]), bits(&[lf.fx, lf.fy, lf.mz]));
                }
            }
        }
        if cfg!(target_arch = "x86_64") && !simd_available() {
            eprintln!("note: no AVX on this processor; only the scalar loop was compared");
        }
    }
}
