//! The USFD (University of Sheffield) wheel wear function and the per-cell depth it implies.
//!
//! Wear index of a FASTSIM cell: `I_w = |p| |gamma|` in N/mm^2, with `|p|` the magnitude of the
//! local tangential traction (N/mm^2) and `|gamma|` the magnitude of the local slip
//! (dimensionless, per unit rolling distance; zero in the stick zone).
//!
//! Wear rate `K_w` in ug/(m mm^2) (micrograms of material per metre rolled per mm^2 of contact
//! area), exactly as published (Lewis & Olofsson, Braghin et al., `docs/wear.md`):
//!
//! | regime | `I_w` (N/mm^2) | `K_w` |
//! | --- | --- | --- |
//! | K1 mild | `I_w < 10.4` | `5.3 I_w` |
//! | K2 severe | `10.4 <= I_w <= 77.2` | `55.0` |
//! | K3 catastrophic | `I_w > 77.2` | `61.9 I_w - 4778.7` |
//!
//! The function is kept as published: it is continuous to rounding at 10.4 (5.3 * 10.4 = 55.12)
//! but jumps at 77.2 (the K3 branch gives 0.98 there and reaches 55 only at I_w ~ 78.09).
//!
//! Depth removed in one cell while a wheel particle crosses it:
//! `delta = K_w dx / rho`. With `K_w` in ug/(m mm^2) and `dx` in m, `K_w dx` is in ug/mm^2, and
//! 1 ug/mm^2 = 1e-9 kg / 1e-6 m^2 = 1e-3 kg/m^2; dividing by `rho` (kg/m^3) gives metres.

/// Lower breakpoint between the mild (K1) and severe (K2) regimes (N/mm^2).
pub const I_W_K1_K2: f64 = 10.4;
/// Upper breakpoint between the severe (K2) and catastrophic (K3) regimes (N/mm^2).
pub const I_W_K2_K3: f64 = 77.2;
/// Conversion of a wear-rate product `K_w dx` from ug/mm^2 to kg/m^2.
pub const UG_PER_MM2_TO_KG_PER_M2: f64 = 1e-3;
/// Conversion of a traction from Pa to N/mm^2.
pub const PA_TO_N_PER_MM2: f64 = 1e-6;

/// USFD wear rate `K_w` (ug/(m mm^2)) for a wear index `i_w` (N/mm^2), three regimes exactly as
/// published. Negative or non-finite input (non-physical) gives 0.
#[inline]
pub fn usfd_rate(i_w: f64) -> f64 {
    if !i_w.is_finite() || i_w <= 0.0 {
        0.0
    } else if i_w < I_W_K1_K2 {
        5.3 * i_w
    } else if i_w <= I_W_K2_K3 {
        55.0
    } else {
        61.9 * i_w - 4778.7
    }
}

/// [`usfd_rate`] for a wear index known to be finite and non-negative (the hot loop of the
/// wear model): the same three regimes, written as selects so that the loop vectorises.
/// `i_w = 0` gives 0 (K1 branch).
#[inline(always)]
pub fn usfd_rate_nonneg(i_w: f64) -> f64 {
    debug_assert!(i_w >= 0.0, "wear index must be >= 0");
    let k1 = 5.3 * i_w;
    let k3 = 61.9 * i_w - 4778.7;
    let k = if i_w <= I_W_K2_K3 { 55.0 } else { k3 };
    if i_w < I_W_K1_K2 {
        k1
    } else {
        k
    }
}

/// Depth (m) removed from the wheel in one cell of length `dx` (m) along the rolling direction,
/// for a traction magnitude `p_pa` (Pa), a slip magnitude `slip` (-) and a density `rho`
/// (kg/m^3): `delta = K_w(|p| |gamma|) dx / rho` with the unit conversions of the module doc.
#[inline]
pub fn cell_depth(p_pa: f64, slip: f64, dx: f64, rho: f64) -> f64 {
    let i_w = p_pa.abs() * PA_TO_N_PER_MM2 * slip.abs();
    usfd_rate(i_w) * dx * UG_PER_MM2_TO_KG_PER_M2 / rho
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regimes_and_breakpoints() {
        assert_eq!(usfd_rate(0.0), 0.0);
        assert_eq!(usfd_rate(-1.0), 0.0);
        assert_eq!(usfd_rate(f64::NAN), 0.0);
        assert!((usfd_rate(2.0) - 10.6).abs() < 1e-12);
        assert!((usfd_rate(10.399_999) - 5.3 * 10.399_999).abs() < 1e-9);
        assert_eq!(usfd_rate(10.4), 55.0);
        assert_eq!(usfd_rate(77.2), 55.0);
        let k3 = 61.9 * 77.200_001 - 4778.7;
        assert!((usfd_rate(77.200_001) - k3).abs() < 1e-9);
        assert!(k3 < 1.1, "K3 starts near 0 above 77.2, got {k3}");
        for &i in &[
            0.0, 1.0, 10.399, 10.4, 10.401, 50.0, 77.2, 77.201, 100.0, 1e4,
        ] {
            assert_eq!(usfd_rate_nonneg(i), usfd_rate(i), "I_w {i}");
        }
    }

    #[test]
    fn cell_depth_units() {
        // p = 100 MPa = 100 N/mm^2, slip 0.05 -> I_w = 5 -> K_w = 26.5 ug/(m mm^2);
        // dx = 1 mm -> 0.0265 ug/mm^2 = 2.65e-5 kg/m^2 -> / 7800 = 3.397e-9 m.
        let d = cell_depth(100e6, 0.05, 1e-3, 7800.0);
        let expected = 26.5 * 1e-3 * 1e-3 / 7800.0;
        assert!((d - expected).abs() < 1e-15 * expected.max(1.0));
        assert!((d - 3.397_435_897e-9).abs() < 1e-17);
    }
}
