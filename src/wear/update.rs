//! Removal of a wear depth distribution from a wheel profile along the local profile normal.
//!
//! The profile is a single-valued curve `r(s)` given by points `(s_i, r_i)`, `s` the lateral
//! profile coordinate (from the taping line, + towards the flange) and `r` the radius (any
//! coordinate increasing away from the wheel axis: material lies at smaller `r`). A normal wear
//! depth `d(s)` moves each point inwards along the unit normal
//! `n = (-r', 1) / sqrt(1 + r'^2)`:
//! `(s_i, r_i) -> (s_i - d_i n_s, r_i - d_i n_r)`, with `r'` from central differences (one-sided
//! at the ends). The displaced points no longer lie at the original `s_i`, so the new curve is
//! re-sampled at the original `s_i` by linear interpolation between displaced points (linear
//! extrapolation of the end segments). For a straight cone `r = r_0 + s tan(alpha)` and a
//! uniform `d` this lowers `r` by exactly `d / cos(alpha) = d sqrt(1 + tan^2 alpha)`.
//!
//! Valid while the depth removed per update is small compared with the profile's radius of
//! curvature and point spacing (true for one revolution's wear, well below 1 um), so the
//! displaced points stay ordered in `s`; otherwise the first-order radial equivalent
//! `r - d sqrt(1 + r'^2)` is used (same to first order in `d`, exact on a cone).

/// Displaces the profile `(s, r)` inwards along its normal by the depth `depth_at(s_i)` and
/// re-samples the result at the original `s` into `r_out` (resized to `s.len()`).
///
/// Errors: lengths differ, fewer than 2 points, `s` not strictly increasing, non-finite depth.
/// If the displaced points fold over (depth larger than the point spacing allows, e.g. with a
/// huge mileage factor on a steep face), the first-order radial equivalent
/// `r - d sqrt(1 + r'^2)` at the same `s` is used instead.
pub fn remove_along_normal(
    s: &[f64],
    r: &[f64],
    depth_at: impl Fn(f64) -> f64,
    r_out: &mut Vec<f64>,
) -> Result<(), String> {
    remove_along_normal_with(s, r, depth_at, r_out, &mut NormalWork::default())
}

/// Work vectors of [`remove_along_normal_with`] (kept by the caller and reused).
#[derive(Debug, Clone, Default)]
pub struct NormalWork {
    sd: Vec<f64>,
    rd: Vec<f64>,
    radial: Vec<f64>,
}

/// [`remove_along_normal`] with its work vectors kept by the caller: the same values bit for
/// bit, no allocation once `r_out` and `work` have grown.
pub fn remove_along_normal_with(
    s: &[f64],
    r: &[f64],
    depth_at: impl Fn(f64) -> f64,
    r_out: &mut Vec<f64>,
    work: &mut NormalWork,
) -> Result<(), String> {
    let n = s.len();
    if r.len() != n {
        return Err(format!(
            "remove_along_normal: lengths differ (s {}, r {})",
            n,
            r.len()
        ));
    }
    if n < 2 {
        return Err("remove_along_normal: need at least 2 profile points".to_string());
    }
    if !s.windows(2).all(|p| p[1] > p[0]) {
        return Err("remove_along_normal: s must be strictly increasing".to_string());
    }
    let NormalWork { sd, rd, radial } = work;
    for v in [&mut *sd, &mut *rd, &mut *radial] {
        v.clear();
    }
    for i in 0..n {
        let (i0, i1) = if i == 0 {
            (0, 1)
        } else if i == n - 1 {
            (n - 2, n - 1)
        } else {
            (i - 1, i + 1)
        };
        let slope = (r[i1] - r[i0]) / (s[i1] - s[i0]);
        let norm = (1.0 + slope * slope).sqrt();
        let d = depth_at(s[i]);
        if !d.is_finite() {
            return Err(format!(
                "remove_along_normal: non-finite depth at s = {}",
                s[i]
            ));
        }
        // n = (-slope, 1)/norm; new point = old - d n.
        sd.push(s[i] + d * slope / norm);
        rd.push(r[i] - d / norm);
        // First-order equivalent at the same s (used if the displaced points fold).
        radial.push(r[i] - d * norm);
    }
    r_out.clear();
    if !sd.windows(2).all(|p| p[1] > p[0]) {
        // Depth too large for the point spacing: fall back to the radial equivalent
        // r - d sqrt(1 + r'^2), identical to first order in d (exact on a cone).
        r_out.extend_from_slice(radial);
        return Ok(());
    }
    r_out.reserve(n);
    let mut seg = 0usize;
    for &si in s {
        while seg + 2 < n && sd[seg + 1] < si {
            seg += 1;
        }
        let t = (si - sd[seg]) / (sd[seg + 1] - sd[seg]);
        r_out.push(rd[seg] + t * (rd[seg + 1] - rd[seg]));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_lowered_by_d_over_cos() {
        let alpha: f64 = 0.3;
        let s: Vec<f64> = (0..41).map(|i| -0.02 + i as f64 * 1e-3).collect();
        let r: Vec<f64> = s.iter().map(|&x| 0.5 + x * alpha.tan()).collect();
        let d = 1e-4;
        let mut out = Vec::new();
        remove_along_normal(&s, &r, |_| d, &mut out).unwrap();
        for (a, b) in out.iter().zip(&r) {
            assert!(((b - a) - d / alpha.cos()).abs() < 1e-14);
        }
        // A convex crest (r = -|s|) and a depth larger than the point spacing fold the displaced
        // points: radial fallback r - d sqrt(1 + r'^2) (r' = 0 at the kink, +-1 elsewhere).
        let big = 5e-3;
        let rk: Vec<f64> = s.iter().map(|&x| -x.abs()).collect();
        remove_along_normal(&s, &rk, |_| big, &mut out).unwrap();
        for (i, (a, b)) in out.iter().zip(&rk).enumerate() {
            let expected = if i == 20 { big } else { big * 2f64.sqrt() };
            assert!(((b - a) - expected).abs() < 1e-12, "i {i}");
        }
    }
}
