//! The FASTSIM cell loop of [`super::fastsim`] on four strips per AVX vector, and its
//! single-precision loop on eight (x86-64, chosen at run time where the processor has AVX).
//!
//! Every lane performs exactly the scalar loop's IEEE operations in the same order (no fused
//! multiply-add, no reassociation), so the result is bit for bit the scalar one on every
//! machine; the branch `if |q|^2 > bound^2 { q *= bound / |q| }` becomes a blend that keeps `q`
//! where the cell sticks (its unused quotient is discarded), and a vector whose four cells all
//! stick skips the square root and the divisions (`q` and a zero slip, exactly what the blend
//! gives). The per-cell field is written through bounds-checked indexing.

use super::fastsim::{CellConsts, Lanes, PatchSolution};
use std::arch::x86_64::*;

/// The cell loop of strips `j0 .. j0 + L` (`L` = 4 or 8: one or two vectors of four strips,
/// interleaved so that the long-latency square root and division of independent strips
/// overlap): per strip `[sum p_x, sum p_y, sum (x p_y - y p_x), slipping cells]` (before the
/// cell area), and the cell tractions and slips into `s` (the double-precision loop of
/// [`super::fastsim::Fastsim::solve`]).
///
/// # Safety
/// The processor must support AVX.
#[target_feature(enable = "avx")]
pub(super) unsafe fn cells<const L: usize>(
    s: &mut PatchSolution,
    j0: usize,
    k: &CellConsts<f64>,
    lanes: &Lanes<f64, L>,
) -> [[f64; 4]; L] {
    assert!(L == 4 || L == 8, "four or eight strips");
    let nv = L / 4;
    let nx = s.nx;
    let zero = _mm256_setzero_pd();
    let mut aj = [zero; 2];
    let mut dx = [zero; 2];
    let mut ey = [zero; 2];
    let mut y = [zero; 2];
    let mut rate_x = [zero; 2];
    for v in 0..nv {
        aj[v] = _mm256_loadu_pd(lanes.aj[4 * v..].as_ptr());
        dx[v] = _mm256_loadu_pd(lanes.dx[4 * v..].as_ptr());
        ey[v] = _mm256_loadu_pd(lanes.ey[4 * v..].as_ptr());
        y[v] = _mm256_loadu_pd(lanes.y[4 * v..].as_ptr());
        rate_x[v] = _mm256_loadu_pd(lanes.rate_x[4 * v..].as_ptr());
    }
    let rate_y = _mm256_set1_pd(k.rate_y);
    let spin_half = _mm256_set1_pd(k.spin_half);
    let mu_pmax = _mm256_set1_pd(k.mu_pmax);
    let inv_a2 = _mm256_set1_pd(k.inv_a2);
    let lx = _mm256_set1_pd(k.lx);
    let ly = _mm256_set1_pd(k.ly);
    let one = _mm256_set1_pd(1.0);
    let mut x = aj;
    let mut px = [zero; 2];
    let mut py = [zero; 2];
    let (mut ax, mut ay, mut am, mut an) = ([zero; 2], [zero; 2], [zero; 2], [zero; 2]);
    let mut buf = [[0.0f64; 4]; 4];
    for i in 0..nx {
        let fi = _mm256_set1_pd(i as f64 + 0.5);
        for v in 0..nv {
            // xn = a_j - fi dx;  h = x - xn
            let xn = _mm256_sub_pd(aj[v], _mm256_mul_pd(fi, dx[v]));
            let h = _mm256_sub_pd(x[v], xn);
            // qx = px - rate_x h;  qy = py - (rate_y + (spin 0.5) (x + xn)) h
            let qx = _mm256_sub_pd(px[v], _mm256_mul_pd(rate_x[v], h));
            let ry = _mm256_add_pd(rate_y, _mm256_mul_pd(spin_half, _mm256_add_pd(x[v], xn)));
            let qy = _mm256_sub_pd(py[v], _mm256_mul_pd(ry, h));
            // bound = mu_pmax (ey - (xn xn) inv_a2)
            let bound = _mm256_mul_pd(
                mu_pmax,
                _mm256_sub_pd(ey[v], _mm256_mul_pd(_mm256_mul_pd(xn, xn), inv_a2)),
            );
            let t2 = _mm256_add_pd(_mm256_mul_pd(qx, qx), _mm256_mul_pd(qy, qy));
            let slip = _mm256_cmp_pd::<_CMP_GT_OQ>(t2, _mm256_mul_pd(bound, bound));
            // four sticking cells need no quotient (`f = 1`, `q * 1 = q` exactly)
            let any = _mm256_movemask_pd(slip) != 0;
            let (tx, ty) = if any {
                let f = _mm256_blendv_pd(one, _mm256_div_pd(bound, _mm256_sqrt_pd(t2)), slip);
                (_mm256_mul_pd(qx, f), _mm256_mul_pd(qy, f))
            } else {
                (qx, qy)
            };
            // slip w = (L / h) (p_s - q) where the cell slips, 0 where it sticks
            let (wx, wy) = if any {
                let d = _mm256_div_pd(lx, h);
                let wx = _mm256_and_pd(slip, _mm256_mul_pd(d, _mm256_sub_pd(tx, qx)));
                let d = _mm256_div_pd(ly, h);
                (
                    wx,
                    _mm256_and_pd(slip, _mm256_mul_pd(d, _mm256_sub_pd(ty, qy))),
                )
            } else {
                (zero, zero)
            };
            let [bx, by, bpx, bpy] = &mut buf;
            _mm256_storeu_pd(bx.as_mut_ptr(), wx);
            _mm256_storeu_pd(by.as_mut_ptr(), wy);
            _mm256_storeu_pd(bpx.as_mut_ptr(), tx);
            _mm256_storeu_pd(bpy.as_mut_ptr(), ty);
            let strips =
                (j0 + 4 * v..).zip(bx.iter().zip(by.iter()).zip(bpx.iter().zip(bpy.iter())));
            for (j, ((&wx, &wy), (&tx, &ty))) in strips {
                let idx = j * nx + i;
                s.sx[idx] = wx;
                s.sy[idx] = wy;
                s.px[idx] = tx;
                s.py[idx] = ty;
            }
            an[v] = _mm256_add_pd(an[v], _mm256_and_pd(slip, one));
            ax[v] = _mm256_add_pd(ax[v], tx);
            ay[v] = _mm256_add_pd(ay[v], ty);
            am[v] = _mm256_add_pd(
                am[v],
                _mm256_sub_pd(_mm256_mul_pd(xn, ty), _mm256_mul_pd(y[v], tx)),
            );
            px[v] = tx;
            py[v] = ty;
            x[v] = xn;
        }
    }
    let mut sums = [[0.0f64; 4]; L];
    for v in 0..nv {
        for (acc, out) in [ax[v], ay[v], am[v], an[v]].into_iter().zip(buf.iter_mut()) {
            _mm256_storeu_pd(out.as_mut_ptr(), acc);
        }
        for l in 0..4 {
            sums[4 * v + l] = [buf[0][l], buf[1][l], buf[2][l], buf[3][l]];
        }
    }
    sums
}

/// The single-precision cell loop of [`super::fastsim`] on strips `j0 .. j0 + L` (`L` = 8 or
/// 16: one or two vectors of eight strips, interleaved): per strip `[sum p_x, sum p_y,
/// sum (x p_y - y p_x), slipping cells]` (before the cell area), and with `FIELD` the cell
/// tractions and slips (as double); every lane the scalar single-precision loop's operations
/// in the same order (bit for bit its result).
///
/// # Safety
/// The processor must support AVX.
#[target_feature(enable = "avx")]
pub(super) unsafe fn cells_f32<const L: usize, const FIELD: bool>(
    s: &mut PatchSolution,
    j0: usize,
    k: &CellConsts<f32>,
    lanes: &Lanes<f32, L>,
) -> [[f32; 4]; L] {
    assert!(L == 8 || L == 16, "eight or sixteen strips");
    let nv = L / 8;
    let nx = s.nx;
    let zero = _mm256_setzero_ps();
    let mut aj = [zero; 2];
    let mut dx = [zero; 2];
    let mut ey = [zero; 2];
    let mut y = [zero; 2];
    let mut rate_x = [zero; 2];
    for v in 0..nv {
        aj[v] = _mm256_loadu_ps(lanes.aj[8 * v..].as_ptr());
        dx[v] = _mm256_loadu_ps(lanes.dx[8 * v..].as_ptr());
        ey[v] = _mm256_loadu_ps(lanes.ey[8 * v..].as_ptr());
        y[v] = _mm256_loadu_ps(lanes.y[8 * v..].as_ptr());
        rate_x[v] = _mm256_loadu_ps(lanes.rate_x[8 * v..].as_ptr());
    }
    let rate_y = _mm256_set1_ps(k.rate_y);
    let spin_half = _mm256_set1_ps(k.spin_half);
    let mu_pmax = _mm256_set1_ps(k.mu_pmax);
    let inv_a2 = _mm256_set1_ps(k.inv_a2);
    let (lx, ly) = (_mm256_set1_ps(k.lx), _mm256_set1_ps(k.ly));
    let one = _mm256_set1_ps(1.0);
    let mut cell = [[0.0f32; 8]; 4];
    let mut x = aj;
    let mut px = [zero; 2];
    let mut py = [zero; 2];
    let (mut ax, mut ay, mut am, mut an) = ([zero; 2], [zero; 2], [zero; 2], [zero; 2]);
    for i in 0..nx {
        let fi = _mm256_set1_ps(i as f32 + 0.5);
        for v in 0..nv {
            let xn = _mm256_sub_ps(aj[v], _mm256_mul_ps(fi, dx[v]));
            let h = _mm256_sub_ps(x[v], xn);
            let qx = _mm256_sub_ps(px[v], _mm256_mul_ps(rate_x[v], h));
            let ry = _mm256_add_ps(rate_y, _mm256_mul_ps(spin_half, _mm256_add_ps(x[v], xn)));
            let qy = _mm256_sub_ps(py[v], _mm256_mul_ps(ry, h));
            let bound = _mm256_mul_ps(
                mu_pmax,
                _mm256_sub_ps(ey[v], _mm256_mul_ps(_mm256_mul_ps(xn, xn), inv_a2)),
            );
            let t2 = _mm256_add_ps(_mm256_mul_ps(qx, qx), _mm256_mul_ps(qy, qy));
            let slip = _mm256_cmp_ps::<_CMP_GT_OQ>(t2, _mm256_mul_ps(bound, bound));
            let any = _mm256_movemask_ps(slip) != 0;
            let (tx, ty) = if any {
                let f = _mm256_blendv_ps(one, _mm256_div_ps(bound, _mm256_sqrt_ps(t2)), slip);
                (_mm256_mul_ps(qx, f), _mm256_mul_ps(qy, f))
            } else {
                (qx, qy)
            };
            if FIELD {
                // slip w = (L / h) (p_s - q) where the cell slips, 0 where it sticks
                let (wx, wy) = if any {
                    let d = _mm256_div_ps(lx, h);
                    let wx = _mm256_and_ps(slip, _mm256_mul_ps(d, _mm256_sub_ps(tx, qx)));
                    let d = _mm256_div_ps(ly, h);
                    (
                        wx,
                        _mm256_and_ps(slip, _mm256_mul_ps(d, _mm256_sub_ps(ty, qy))),
                    )
                } else {
                    (zero, zero)
                };
                let [bx, by, bpx, bpy] = &mut cell;
                _mm256_storeu_ps(bx.as_mut_ptr(), wx);
                _mm256_storeu_ps(by.as_mut_ptr(), wy);
                _mm256_storeu_ps(bpx.as_mut_ptr(), tx);
                _mm256_storeu_ps(bpy.as_mut_ptr(), ty);
                for l in 0..8 {
                    let idx = (j0 + 8 * v + l) * nx + i;
                    s.sx[idx] = f64::from(bx[l]);
                    s.sy[idx] = f64::from(by[l]);
                    s.px[idx] = f64::from(bpx[l]);
                    s.py[idx] = f64::from(bpy[l]);
                }
            }
            an[v] = _mm256_add_ps(an[v], _mm256_and_ps(slip, one));
            ax[v] = _mm256_add_ps(ax[v], tx);
            ay[v] = _mm256_add_ps(ay[v], ty);
            am[v] = _mm256_add_ps(
                am[v],
                _mm256_sub_ps(_mm256_mul_ps(xn, ty), _mm256_mul_ps(y[v], tx)),
            );
            px[v] = tx;
            py[v] = ty;
            x[v] = xn;
        }
    }
    let mut sums = [[0.0f32; 4]; L];
    let mut buf = [[0.0f32; 8]; 4];
    for v in 0..nv {
        for (acc, out) in [ax[v], ay[v], am[v], an[v]].into_iter().zip(buf.iter_mut()) {
            _mm256_storeu_ps(out.as_mut_ptr(), acc);
        }
        for l in 0..8 {
            sums[8 * v + l] = [buf[0][l], buf[1][l], buf[2][l], buf[3][l]];
        }
    }
    sums
}
