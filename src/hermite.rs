//! Cubic Hermite basis on the unit interval, shared by the table look-ups (the irregularity
//! table, the Kik-Piotrowski self-term table) and the contact scan's skip estimate.
//!
//! On `t in [0, 1]` the interpolant of the end values `p0, p1` and end slopes `m0, m1` (per
//! unit of `t`, i.e. slopes times the interval length) is
//!
//! ```text
//! p(t) = h00 p0 + h10 m0 + h01 p1 + h11 m1
//! h00 = 2t^3 - 3t^2 + 1,  h10 = t^3 - 2t^2 + t,  h01 = -2t^3 + 3t^2,  h11 = t^3 - t^2
//! ```

/// The basis `[h00, h10, h01, h11]` at `t` (see the module doc).
#[inline(always)]
pub fn weights(t: f64) -> [f64; 4] {
    let t2 = t * t;
    let t3 = t2 * t;
    [
        2.0 * t3 - 3.0 * t2 + 1.0,
        t3 - 2.0 * t2 + t,
        -2.0 * t3 + 3.0 * t2,
        t3 - t2,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_from_its_end_values_and_slopes() {
        // p(t) = 1 - 2t + 0.5t^2 + 3t^3: p(0) = 1, p'(0) = -2, p(1) = 2.5, p'(1) = 8
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            let [h00, h10, h01, h11] = weights(t);
            let p = h00 * 1.0 + h10 * -2.0 + h01 * 2.5 + h11 * 8.0;
            let exact = 1.0 - 2.0 * t + 0.5 * t * t + 3.0 * t * t * t;
            assert!((p - exact).abs() < 1e-14, "t {t}: {p} vs {exact}");
        }
    }
}
