//! Random track irregularities by the spectral representation method
//! (`docs/track.md`, "Irregularities").
//!
//! # Method
//! Each source channel `c` is a sum of harmonics with independent uniform random phases
//!
//! ```text
//! r_c(x) = sum_n a_n cos(Omega_n x + theta_n),   a_n = sqrt(2 S_c(Omega_n) dOmega)
//! ```
//!
//! with `S_c` the one-sided PSD in m^2/(rad/m) and linearly spaced circular spatial frequencies
//! `Omega_n = n dOmega` covering the wavelength band `[lambda_min, lambda_max]`
//! (`Omega_lo = 2 pi / lambda_max`, `Omega_hi = 2 pi / lambda_min`). Harmonic `n` stands for the
//! bin `[(n - 1/2) dOmega, (n + 1/2) dOmega]`; every bin overlapping the band is used, and
//! `S dOmega` is refined to the exact variance of its in-band part, `a_n^2 / 2 = int S dOmega`
//! over `bin ∩ band` (Simpson, 8 panels: the edge bins carry only their in-band share, which
//! matters for the steep `1/Omega^2` FRA spectra at the long-wave end). The variance of each
//! channel is then `sum_n a_n^2 / 2 = int S dOmega` over the band. The frequency spacing is
//! `dOmega = 2 pi / P` with the period `P = M dx`, `dx` = [`TABLE_SPACING`] and `M` a power of
//! two, at least [`MIN_FFT_LEN`] (P = 3276.8 m, about 3200 harmonics per channel for the
//! default bands), increased if the table is longer than `P` (so the sample never repeats within
//! the table) or if fewer than [`MIN_HARMONICS`] harmonics fall into a narrow band.
//!
//! The sum is evaluated once, at construction, on the grid `x_j = j dx` covering
//! `[s_min, s_max]` (plus two nodes each side): since `Omega_n x_j = 2 pi n j / M + const`, the
//! sum at all grid points is exactly an inverse discrete Fourier transform, computed with a
//! radix-2 FFT written here (exact evaluation of the same sum of cosines, `O(M log M)` instead of
//! `O(N_harmonics N_points)` for a phasor rotation). Each node stores the value and the exact
//! derivative `-sum a_n Omega_n sin(...)` (a second transform), and [`Irregularity::at`]
//! interpolates with cubic Hermite polynomials (error bound `(Omega dx)^4 / 384` of a wave's
//! amplitude, 1.6e-6 for the shortest 1 m wave at `dx = 0.025 m`; measured against the direct
//! sum: below 1e-7 of the rms, see `tests/irregularity.rs`). The grid is aligned to multiples of `dx` and the
//! harmonics depend only on the seed, the spectrum and the band (while the table fits in
//! `P`), so the irregularity at a given `s` does not depend on `s_min`, `s_max` (up to
//! round-off, ~1e-16 m, from the different FFT input phases).
//!
//! Cost (measured in `tests/irregularity.rs`, 2-core machine under load): construction for
//! the 1090 m R300 track plus margins (46 800 nodes, 3212 harmonics) about 0.2 s; a lookup
//! [`Irregularity::at_and_slope`] a few tens of ns. The table holds 64 bytes per node
//! (about 3 MB for 1200 m), serialised with the state.
//!
//! # Random numbers
//! Phases `theta_n = 2 pi u`, `u` uniform in `[0, 1)` from the top 53 bits of xoshiro256**
//! (Blackman & Vigna 2018), one generator per source channel, its state filled by SplitMix64
//! from `seed` (sign-extended to 64 bits) XOR a per-channel constant. Deterministic: the same
//! parameters give bit-identical tables (the phases are bit-identical everywhere; the table
//! also uses `sin`/`cos` of the platform's math library, so it is bit-identical for the same
//! build and platform).
//!
//! # Spectra and channels
//! Output channels are the left and right rail vertical (`z`, + up) and lateral (`y`, + left)
//! deviations, in m.
//!
//! **1, Chinese trunk line** (60 kg/m CWR, main lines): `S(f) = A (f^2 + B f + C) /
//! (f^4 + D f^3 + E f^2 + F f + G)`, f in cycle/m, S in mm^2/(cycle/m) (so `a_n = sqrt(2 S(f_n)
//! df)` with `df = dOmega / 2 pi` and S times 1e-6 for m^2). Its four channels are the left/right
//! rail vertical and alignment irregularities directly, generated independently. *Restriction:*
//! the fits of the right vertical, left and right alignment have a real denominator root (a
//! pole) at f = 0.0151, 0.0151, 0.0164 cycle/m (wavelengths 66, 66, 61 m); S is negative below
//! and unbounded next to it, so the fit is not usable there. The generation band of this
//! spectrum is therefore limited to wavelengths up to [`CHINESE_MAX_WAVELENGTH`] = 50 m
//! *(assumed; the range on which the published fit behaves like a track spectrum)*, and S is
//! checked positive and finite at every harmonic used (error otherwise).
//! [`Irregularity::wavelength_band`] reports the band actually used.
//!
//! **2, US FRA classes 1..6**: Omega in rad/m, S in cm^2/(rad/m) (times 1e-4 for m^2),
//! `k = 0.25`: vertical profile `S_v = k A_v Oc^2 / (O^2 (O^2 + Oc^2))`, alignment
//! `S_a = k A_a Oc^2 / (O^2 (O^2 + Oc^2))`, cross-level and gauge
//! `S_c = S_g = 4 k A_v Oc^2 / ((O^2 + Oc^2)(O^2 + Os^2))` (as the data file gives them; taken as
//! one-sided). Four independent source channels: vertical profile `v` (mean of the two rails'
//! heights), cross-level `c` (left minus right height, m), alignment `a` (mean lateral position
//! of the two rails) and gauge `g` (left minus right lateral position, + = gauge widening).
//! The rails follow from the definitions: `z_L = v + c/2`, `z_R = v - c/2`, `y_L = a + g/2`,
//! `y_R = a - g/2`.
//!
//! The scale factor multiplies all channels. Disabled, or scale 0: everything is zero.
//! Outside the table range `at` returns the value of the nearest end node and `slope_at` zero.

use crate::hermite;
use crate::params::IrregularityParams;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Table node spacing (m).
pub const TABLE_SPACING: f64 = 0.025;
/// Minimum FFT length: the period `MIN_FFT_LEN * TABLE_SPACING` = 3276.8 m.
pub const MIN_FFT_LEN: usize = 1 << 17;
/// Largest FFT length (memory bound: 2^23 nodes, a 209 km period).
pub const MAX_FFT_LEN: usize = 1 << 23;
/// Minimum number of harmonics per channel in the band (reached by lengthening the period,
/// up to [`MAX_FFT_LEN`]).
pub const MIN_HARMONICS: usize = 2048;
/// Longest wavelength (m) used with the Chinese trunk-line fit (see the module docs).
pub const CHINESE_MAX_WAVELENGTH: f64 = 50.0;
/// Shortest wavelength accepted, in table spacings (Hermite accuracy, Nyquist).
const MIN_WAVELENGTH_NODES: f64 = 8.0;

/// Chinese trunk-line coefficients A..G per channel: left vertical, right vertical, left
/// alignment, right alignment.
pub const CHINESE_COEFFS: [[f64; 7]; 4] = [
    [0.1270, -2.1531, 1.5503, 4.9835, 1.3891, -0.0327, 0.0018],
    [0.3326, -1.3757, 0.5497, 2.4907, 0.4057, 0.0858, -0.0014],
    [0.0627, -1.1840, 0.6773, 2.1237, -0.0847, 0.0340, -0.0005],
    [0.1595, -1.3853, 0.6671, 2.3331, 0.2561, 0.0928, -0.0016],
];

/// FRA class table: `[A_v, A_a, Omega_s, Omega_c]` for classes 1..6 (cm^2 rad/m, rad/m).
pub const FRA_CLASSES: [[f64; 4]; 6] = [
    [1.2107, 3.3634, 0.6046, 0.8245],
    [1.0181, 1.2107, 0.9308, 0.8245],
    [0.6816, 0.4128, 0.8520, 0.8245],
    [0.5376, 0.3027, 1.1312, 0.8245],
    [0.2095, 0.0762, 0.8209, 0.8245],
    [0.0339, 0.0339, 0.4380, 0.8245],
];

/// Irregularity of both rails at one point (m): `z` positive up, `y` positive left.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct IrregularitySample {
    pub left_z: f64,
    pub right_z: f64,
    pub left_y: f64,
    pub right_y: f64,
}

impl IrregularitySample {
    fn from_array(v: [f64; 4]) -> Self {
        Self {
            left_z: v[0],
            right_z: v[1],
            left_y: v[2],
            right_y: v[3],
        }
    }
}

/// The harmonics of the four source channels (kept for the direct reference evaluation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Harmonics {
    /// Frequency spacing dOmega (rad/m).
    d_omega: f64,
    /// Index of the first harmonic: Omega_n = (n_lo + k) dOmega.
    n_lo: usize,
    /// Amplitudes (m, scale included) and phases (rad), per harmonic k, per source channel.
    amp: Vec<[f64; 4]>,
    phase: Vec<[f64; 4]>,
    /// Output channel o = sum_c mix[o][c] * source c.
    mix: [[f64; 4]; 4],
}

/// Pre-generated random irregularities of both rails over a range of the track.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Irregularity {
    /// Distance of node 0 (m).
    s0: f64,
    /// Per node: values of the four output channels, then their slopes d/ds.
    table: Vec<[f64; 8]>,
    /// Wavelength band actually generated (m), (min, max); zeros when disabled.
    band: (f64, f64),
    harmonics: Harmonics,
}

impl Irregularity {
    /// Generates the irregularities over `[s_min, s_max]` (m) once at construction
    /// (disabled -> zero).
    pub fn new(p: &IrregularityParams, s_min: f64, s_max: f64) -> Result<Irregularity, String> {
        let zero = Irregularity {
            s0: 0.0,
            table: Vec::new(),
            band: (0.0, 0.0),
            harmonics: Harmonics {
                d_omega: 0.0,
                n_lo: 0,
                amp: Vec::new(),
                phase: Vec::new(),
                mix: [[0.0; 4]; 4],
            },
        };
        if !p.enabled {
            return Ok(zero);
        }
        if !p.scale.is_finite() || p.scale < 0.0 {
            return Err(format!(
                "track.irregularity.scale must be finite and >= 0, got {}",
                p.scale
            ));
        }
        if !(s_min.is_finite() && s_max.is_finite() && s_max > s_min) {
            return Err(format!(
                "irregularity range must be finite with s_max > s_min, got [{s_min}, {s_max}]"
            ));
        }
        let lam_min_ok = MIN_WAVELENGTH_NODES * TABLE_SPACING;
        if !(p.wavelength_min.is_finite() && p.wavelength_min >= lam_min_ok) {
            return Err(format!(
                "irregularity minimum wavelength must be >= {lam_min_ok} m, got {}",
                p.wavelength_min
            ));
        }
        if !(p.wavelength_max.is_finite() && p.wavelength_max > p.wavelength_min) {
            return Err(format!(
                "irregularity maximum wavelength must be finite and above the minimum {} m, got {}",
                p.wavelength_min, p.wavelength_max
            ));
        }
        let (lam_lo, lam_hi, mix) = match p.spectrum {
            1 => {
                let hi = p.wavelength_max.min(CHINESE_MAX_WAVELENGTH);
                if hi <= p.wavelength_min {
                    return Err(format!(
                        "Chinese trunk-line spectrum: band [{}, {}] m is outside the fit's usable \
                         range (wavelengths up to {CHINESE_MAX_WAVELENGTH} m)",
                        p.wavelength_min, p.wavelength_max
                    ));
                }
                let mut id = [[0.0; 4]; 4];
                for (i, row) in id.iter_mut().enumerate() {
                    row[i] = 1.0;
                }
                (p.wavelength_min, hi, id)
            }
            2 => {
                if !(1..=6).contains(&p.fra_class) {
                    return Err(format!(
                        "track.irregularity.fra_class must be 1..6, got {}",
                        p.fra_class
                    ));
                }
                // Sources: v, c, a, g.
                let mix = [
                    [1.0, 0.5, 0.0, 0.0],
                    [1.0, -0.5, 0.0, 0.0],
                    [0.0, 0.0, 1.0, 0.5],
                    [0.0, 0.0, 1.0, -0.5],
                ];
                (p.wavelength_min, p.wavelength_max, mix)
            }
            s => {
                return Err(format!(
                    "track.irregularity.spectrum must be 1 (China trunk line) or 2 (FRA), got {s}"
                ))
            }
        };
        if p.scale == 0.0 {
            return Ok(zero);
        }

        // Table grid aligned to multiples of dx, two extra nodes each side.
        let dx = TABLE_SPACING;
        let j0 = (s_min / dx).floor() - 2.0;
        let j1 = (s_max / dx).ceil() + 2.0;
        let n_nodes = (j1 - j0) as usize + 1;
        if n_nodes > MAX_FFT_LEN {
            return Err(format!(
                "irregularity range [{s_min}, {s_max}] m is too long (at most {} m)",
                (MAX_FFT_LEN as f64 - 5.0) * dx
            ));
        }
        let f_lo = 1.0 / lam_hi;
        let f_hi = 1.0 / lam_lo;
        let mut m = MIN_FFT_LEN;
        while m < MAX_FFT_LEN
            && (m < n_nodes || ((f_hi - f_lo) * m as f64 * dx) < MIN_HARMONICS as f64)
        {
            m *= 2;
        }
        let period = m as f64 * dx;
        let d_omega = 2.0 * PI / period;
        let omega_lo = 2.0 * PI * f_lo;
        let omega_hi = 2.0 * PI * f_hi;
        // Harmonic n stands for the bin [(n - 1/2) dOmega, (n + 1/2) dOmega]; the bins that
        // overlap the band are used, each with the variance of the PSD over its in-band part.
        let n_lo = ((omega_lo / d_omega + 0.5).floor() as usize).max(1);
        let n_hi = (omega_hi / d_omega + 0.5).floor() as usize;
        if n_hi < n_lo {
            return Err("irregularity band contains no harmonic".to_string());
        }
        let count = n_hi - n_lo + 1;

        // Amplitudes a_n = sqrt(2 var_n), var_n = int S dOmega over the bin (Simpson, 8
        // panels), per source channel; S in m^2/(rad/m).
        let psd = |c: usize, omega: f64| -> Result<f64, String> {
            match p.spectrum {
                1 => {
                    let f = omega / (2.0 * PI);
                    let s = chinese_psd(c, f);
                    if !(s.is_finite() && s > 0.0) {
                        return Err(format!(
                            "Chinese trunk-line spectrum channel {c} is not positive at \
                             wavelength {:.3} m (S = {s}); restrict the band",
                            1.0 / f
                        ));
                    }
                    Ok(s * 1e-6 / (2.0 * PI))
                }
                _ => Ok(fra_psd(p.fra_class as usize, c, omega) * 1e-4),
            }
        };
        const PANELS: usize = 8;
        let mut amp = vec![[0.0; 4]; count];
        for (k, a) in amp.iter_mut().enumerate() {
            let n = (n_lo + k) as f64;
            let w0 = ((n - 0.5) * d_omega).max(omega_lo);
            let w1 = ((n + 0.5) * d_omega).min(omega_hi);
            let hw = (w1 - w0) / PANELS as f64;
            for (c, ac) in a.iter_mut().enumerate() {
                let mut sum = 0.0;
                if hw > 0.0 {
                    for i in 0..=PANELS {
                        let wgt = if i == 0 || i == PANELS {
                            1.0
                        } else if i % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        sum += wgt * psd(c, w0 + i as f64 * hw)?;
                    }
                }
                let var = sum * hw / 3.0;
                *ac = p.scale * (2.0 * var).sqrt();
            }
        }
        // Phases: one xoshiro256** stream per source channel.
        let mut phase = vec![[0.0; 4]; count];
        for c in 0..4 {
            let mut rng = Xoshiro256::new((p.seed as i64 as u64) ^ CHANNEL_SALT[c]);
            for ph in phase.iter_mut() {
                ph[c] = 2.0 * PI * rng.next_f64();
            }
        }
        let harmonics = Harmonics {
            d_omega,
            n_lo,
            amp,
            phase,
            mix,
        };

        // Evaluate on the grid with inverse FFTs: node j at x = s0 + j dx.
        let s0 = j0 * dx;
        let mut table = vec![[0.0; 8]; n_nodes];
        let fft = Fft::new(m);
        let mut re = vec![0.0; m];
        let mut im = vec![0.0; m];
        for (o, mix_o) in mix.iter().enumerate() {
            for deriv in 0..2 {
                re.iter_mut().for_each(|v| *v = 0.0);
                im.iter_mut().for_each(|v| *v = 0.0);
                for k in 0..count {
                    let n = n_lo + k;
                    let omega = n as f64 * d_omega;
                    // Complex coefficient of e^{2 pi i n j / M}: sum over sources.
                    let (mut cr, mut ci) = (0.0, 0.0);
                    for (c, &w) in mix_o.iter().enumerate() {
                        if w != 0.0 {
                            let arg = harmonics.phase[k][c] + omega * s0;
                            let a = w * harmonics.amp[k][c];
                            cr += a * arg.cos();
                            ci += a * arg.sin();
                        }
                    }
                    if deriv == 1 {
                        // Multiply by i Omega.
                        let t = cr;
                        cr = -omega * ci;
                        ci = omega * t;
                    }
                    re[n % m] = cr;
                    im[n % m] = ci;
                }
                fft.inverse_unnormalised(&mut re, &mut im);
                for (j, node) in table.iter_mut().enumerate() {
                    node[deriv * 4 + o] = re[j];
                }
            }
        }
        Ok(Irregularity {
            s0,
            table,
            band: (lam_lo, lam_hi),
            harmonics,
        })
    }

    /// Irregularities at distance `s` (m): table lookup and cubic Hermite interpolation.
    /// No allocation.
    #[inline]
    pub fn at(&self, s: f64) -> IrregularitySample {
        match self.locate(s) {
            None => IrregularitySample::default(),
            Some(Loc::Node(j)) => {
                let n = &self.table[j];
                IrregularitySample::from_array([n[0], n[1], n[2], n[3]])
            }
            Some(Loc::Inside(j, t)) => {
                let a = &self.table[j];
                let b = &self.table[j + 1];
                let [h00, h10, h01, h11] = hermite::weights(t);
                let (h10, h11) = (h10 * TABLE_SPACING, h11 * TABLE_SPACING);
                let mut v = [0.0; 4];
                for (c, vc) in v.iter_mut().enumerate() {
                    *vc = h00 * a[c] + h10 * a[4 + c] + h01 * b[c] + h11 * b[4 + c];
                }
                IrregularitySample::from_array(v)
            }
        }
    }

    /// Derivative d/ds (m/m) of each channel at `s`: derivative of the Hermite interpolant.
    /// Zero outside the table. No allocation.
    #[inline]
    pub fn slope_at(&self, s: f64) -> IrregularitySample {
        match self.locate(s) {
            None | Some(Loc::Node(_)) => IrregularitySample::default(),
            Some(Loc::Inside(j, t)) => {
                let a = &self.table[j];
                let b = &self.table[j + 1];
                let t2 = t * t;
                let g00 = (6.0 * t2 - 6.0 * t) / TABLE_SPACING;
                let g10 = 3.0 * t2 - 4.0 * t + 1.0;
                let g01 = -g00;
                let g11 = 3.0 * t2 - 2.0 * t;
                let mut v = [0.0; 4];
                for (c, vc) in v.iter_mut().enumerate() {
                    *vc = g00 * a[c] + g10 * a[4 + c] + g01 * b[c] + g11 * b[4 + c];
                }
                IrregularitySample::from_array(v)
            }
        }
    }

    /// Value and slope at `s` in one lookup (what the contact loop needs per wheel).
    #[inline]
    pub fn at_and_slope(&self, s: f64) -> (IrregularitySample, IrregularitySample) {
        match self.locate(s) {
            None => Default::default(),
            Some(Loc::Node(j)) => {
                let n = &self.table[j];
                (
                    IrregularitySample::from_array([n[0], n[1], n[2], n[3]]),
                    IrregularitySample::default(),
                )
            }
            Some(Loc::Inside(j, t)) => {
                let a = &self.table[j];
                let b = &self.table[j + 1];
                let t2 = t * t;
                let [h00, h10, h01, h11] = hermite::weights(t);
                let (h10, h11) = (h10 * TABLE_SPACING, h11 * TABLE_SPACING);
                let g00 = (6.0 * t2 - 6.0 * t) / TABLE_SPACING;
                let g10 = 3.0 * t2 - 4.0 * t + 1.0;
                let g11 = 3.0 * t2 - 2.0 * t;
                let mut v = [0.0; 4];
                let mut d = [0.0; 4];
                for c in 0..4 {
                    v[c] = h00 * a[c] + h10 * a[4 + c] + h01 * b[c] + h11 * b[4 + c];
                    d[c] = g00 * (a[c] - b[c]) + g10 * a[4 + c] + g11 * b[4 + c];
                }
                (
                    IrregularitySample::from_array(v),
                    IrregularitySample::from_array(d),
                )
            }
        }
    }

    #[inline]
    fn locate(&self, s: f64) -> Option<Loc> {
        let n = self.table.len();
        if n < 2 {
            return None;
        }
        let u = (s - self.s0) / TABLE_SPACING;
        if u.is_nan() || u <= 0.0 {
            return Some(Loc::Node(0));
        }
        let last = (n - 1) as f64;
        if u >= last {
            return Some(Loc::Node(n - 1));
        }
        let j = (u.floor() as usize).min(n - 2);
        Some(Loc::Inside(j, u - j as f64))
    }

    /// Reference evaluation of the harmonic sums at `s` (slow: `O(N_harmonics)`), for
    /// verification of the table. Ignores the table range.
    pub fn evaluate_direct(&self, s: f64) -> (IrregularitySample, IrregularitySample) {
        let h = &self.harmonics;
        let mut src = [0.0; 4];
        let mut dsrc = [0.0; 4];
        for (k, (a, ph)) in h.amp.iter().zip(&h.phase).enumerate() {
            let omega = (h.n_lo + k) as f64 * h.d_omega;
            for c in 0..4 {
                let arg = omega * s + ph[c];
                src[c] += a[c] * arg.cos();
                dsrc[c] -= a[c] * omega * arg.sin();
            }
        }
        let mut v = [0.0; 4];
        let mut d = [0.0; 4];
        for o in 0..4 {
            for c in 0..4 {
                v[o] += h.mix[o][c] * src[c];
                d[o] += h.mix[o][c] * dsrc[c];
            }
        }
        (
            IrregularitySample::from_array(v),
            IrregularitySample::from_array(d),
        )
    }

    /// Wavelength band actually generated (m), `(min, max)`; `(0, 0)` when disabled.
    pub fn wavelength_band(&self) -> (f64, f64) {
        self.band
    }

    /// Number of harmonics per source channel (0 when disabled).
    pub fn harmonic_count(&self) -> usize {
        self.harmonics.amp.len()
    }

    /// Range `[first node, last node]` (m) covered by the table; `(0, 0)` when disabled.
    pub fn table_range(&self) -> (f64, f64) {
        if self.table.is_empty() {
            (0.0, 0.0)
        } else {
            (
                self.s0,
                self.s0 + (self.table.len() - 1) as f64 * TABLE_SPACING,
            )
        }
    }

    /// Variance of each source channel (m^2), `sum a_n^2 / 2`: Chinese spectrum
    /// `[left z, right z, left y, right y]`, FRA `[vertical, cross-level, alignment, gauge]`.
    pub fn source_variances(&self) -> [f64; 4] {
        let mut v = [0.0; 4];
        for a in &self.harmonics.amp {
            for c in 0..4 {
                v[c] += 0.5 * a[c] * a[c];
            }
        }
        v
    }
}

enum Loc {
    Node(usize),
    Inside(usize, f64),
}

/// Chinese trunk-line PSD of channel `c` at `f` (cycle/m), mm^2/(cycle/m).
pub fn chinese_psd(c: usize, f: f64) -> f64 {
    let [a, b, cc, d, e, ff, g] = CHINESE_COEFFS[c];
    a * (f * f + b * f + cc) / (f.powi(4) + d * f.powi(3) + e * f * f + ff * f + g)
}

/// FRA PSD (cm^2/(rad/m)) of class `class` (1..6) for source channel `c` (0 vertical,
/// 1 cross-level, 2 alignment, 3 gauge) at `omega` (rad/m).
pub fn fra_psd(class: usize, c: usize, omega: f64) -> f64 {
    let [a_v, a_a, om_s, om_c] = FRA_CLASSES[class - 1];
    let k = 0.25;
    let o2 = omega * omega;
    let c2 = om_c * om_c;
    match c {
        0 => k * a_v * c2 / (o2 * (o2 + c2)),
        2 => k * a_a * c2 / (o2 * (o2 + c2)),
        _ => 4.0 * k * a_v * c2 / ((o2 + c2) * (o2 + om_s * om_s)),
    }
}

/// Per-channel seed salts (arbitrary odd constants).
const CHANNEL_SALT: [u64; 4] = [
    0x9E37_79B9_7F4A_7C15,
    0xBF58_476D_1CE4_E5B9,
    0x94D0_49BB_1331_11EB,
    0xD6E8_FEB8_6659_FD93,
];

/// SplitMix64 (Steele, Lea, Flood 2014), used to seed xoshiro256**.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// xoshiro256** 1.0 (Blackman & Vigna 2018).
struct Xoshiro256 {
    s: [u64; 4],
}

impl Xoshiro256 {
    fn new(seed: u64) -> Self {
        let mut sm = seed;
        let s = [
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
            splitmix64(&mut sm),
        ];
        Self { s }
    }

    fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) from the top 53 bits.
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Iterative radix-2 complex FFT with precomputed twiddles (construction time only).
struct Fft {
    n: usize,
    /// e^{+2 pi i k / n}, k < n/2.
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Fft {
    fn new(n: usize) -> Self {
        debug_assert!(n.is_power_of_two());
        let half = n / 2;
        let mut cos = Vec::with_capacity(half);
        let mut sin = Vec::with_capacity(half);
        for k in 0..half {
            let a = 2.0 * PI * k as f64 / n as f64;
            cos.push(a.cos());
            sin.push(a.sin());
        }
        Self { n, cos, sin }
    }

    /// In place: `X_j = sum_k x_k e^{+2 pi i j k / n}` (no 1/n factor).
    fn inverse_unnormalised(&self, re: &mut [f64], im: &mut [f64]) {
        let n = self.n;
        // Bit-reversal permutation.
        let bits = n.trailing_zeros();
        for i in 0..n {
            let j = i.reverse_bits() >> (usize::BITS - bits);
            if j > i {
                re.swap(i, j);
                im.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let half = len / 2;
            let stride = n / len;
            for start in (0..n).step_by(len) {
                for k in 0..half {
                    let wr = self.cos[k * stride];
                    let wi = self.sin[k * stride];
                    let a = start + k;
                    let b = a + half;
                    let xr = re[b] * wr - im[b] * wi;
                    let xi = re[b] * wi + im[b] * wr;
                    re[b] = re[a] - xr;
                    im[b] = im[a] - xi;
                    re[a] += xr;
                    im[a] += xi;
                }
            }
            len *= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_matches_direct_dft() {
        let n = 16;
        let fft = Fft::new(n);
        let x: Vec<(f64, f64)> = (0..n)
            .map(|k| ((k as f64 * 0.7).sin(), (k as f64 * 1.3).cos()))
            .collect();
        let mut re: Vec<f64> = x.iter().map(|v| v.0).collect();
        let mut im: Vec<f64> = x.iter().map(|v| v.1).collect();
        fft.inverse_unnormalised(&mut re, &mut im);
        for j in 0..n {
            let (mut sr, mut si) = (0.0, 0.0);
            for (k, &(a, b)) in x.iter().enumerate() {
                let ang = 2.0 * PI * (j * k) as f64 / n as f64;
                sr += a * ang.cos() - b * ang.sin();
                si += a * ang.sin() + b * ang.cos();
            }
            assert!((sr - re[j]).abs() < 1e-12 && (si - im[j]).abs() < 1e-12);
        }
    }

    #[test]
    fn xoshiro_reference_vector() {
        // First outputs of xoshiro256** with state [1, 2, 3, 4] (reference implementation).
        let mut r = Xoshiro256 { s: [1, 2, 3, 4] };
        assert_eq!(r.next_u64(), 11520);
        assert_eq!(r.next_u64(), 0);
        assert_eq!(r.next_u64(), 1509978240);
        assert_eq!(r.next_u64(), 1215971899390074240);
    }

    #[test]
    fn chinese_fit_has_poles_above_fifty_metres() {
        // The restriction documented above: S < 0 at 80 m for the three channels with a pole.
        for c in 1..4 {
            assert!(chinese_psd(c, 1.0 / 80.0) < 0.0);
        }
        for c in 0..4 {
            assert!(chinese_psd(c, 1.0 / CHINESE_MAX_WAVELENGTH) > 0.0);
        }
    }
}
