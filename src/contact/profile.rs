//! Wheel and rail profiles: loading the shipped point tables and the continuous representation.
//!
//! # Frames (see `docs/contact.md` and [`crate::frame`])
//! - Wheel: `r(s_w)` = radius minus the nominal rolling radius (m, positive outward) as a function
//!   of `s_w`, the lateral distance from the taping line, positive towards the flange.
//! - Rail: `z(y_r)` = height (m, positive up, 0 at the crown) as a function of `y_r`, the lateral
//!   distance from the head's symmetry axis, positive towards the gauge face; upright (the model
//!   applies the inclination, see [`crate::contact::geometry`]).
//!
//! # File format
//! CSV with two header lines (a `#` comment naming the source, then the column names), then one
//! `y_mm,r_mm` (wheel) or `y_mm,z_mm` (rail) pair per line, in millimetres. Blank lines and lines
//! starting with `#` after the header are ignored; separators `,`, `;`, tab or blanks.
//!
//! # Representation
//! The points are converted to metres and must have strictly increasing abscissae, except that a
//! *fold* is tolerated at the ends, where a nearly vertical face (wheel flange back, rail head
//! sides) turns back: the profile keeps the longest strictly increasing run that contains the
//! key point (wheel: the point nearest the taping line and the flange tip; rail: the crown), and
//! [`range`](WheelProfile::range) reports that run. A fold inside the working part of the profile
//! is an error ([`ProfileError::NonMonotonic`]).
//!
//! Loading from a file (the shipped tables and user-measured profiles) then
//! 1. interpolates the points by a natural cubic spline and resamples it on a uniform grid of
//!    step close to [`PROFILE_GRID_STEP`] (0.1 mm, the wear module's fine grid) spanning the
//!    run exactly,
//! 2. smooths the resampled values by a Reinsch smoothing spline with a half-power cutoff
//!    wavelength [`PROFILE_SMOOTHING_WAVELENGTH`] (0.5 mm *assumed*: removes digitisation and
//!    measurement noise, keeps the 8..13 mm gauge-corner and flange-root radii; on a vertical
//!    face the smoothed curve departs from the points within about 1 mm of it, outside any
//!    contact region).
//!
//! The result is a C2 cubic spline on uniform knots (O(1) evaluation): height, slope and
//! curvature are continuous. [`WheelProfile::from_points`] / [`RailProfile::from_points`]
//! (SI units, used by the wear module to rebuild a worn profile from
//! [`WheelProfile::points`]) interpolate exactly, without further smoothing (the wear module
//! smooths its own update), and keep the given knots when they are uniform, so that
//! `from_points(points())` reproduces the profile.
//!
//! Curvature: signed curvature of the profile curve, positive where the body is convex (wheel
//! tread crown, rail crown): wheel `-r'' / (1 + r'^2)^(3/2)`, rail `-z'' / (1 + z'^2)^(3/2)`.

use super::spline::{lambda_for_cutoff, CubicSpline, SplineWork};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// Target step of the uniform resampling grid (m).
pub const PROFILE_GRID_STEP: f64 = 1.0e-4;
/// Half-power cutoff wavelength of the smoothing applied to loaded tables (m) *(assumed)*.
pub const PROFILE_SMOOTHING_WAVELENGTH: f64 = 0.5e-3;
/// Fewest points a profile table may have.
pub const MIN_PROFILE_POINTS: usize = 4;

/// Error loading or building a profile.
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileError {
    /// The file could not be read.
    Io(String),
    /// A data line (1-based line number in the text) is not two numbers.
    Parse { line: usize, msg: String },
    /// Fewer than [`MIN_PROFILE_POINTS`] usable points.
    TooFewPoints(usize),
    /// The abscissa does not increase strictly at this line (1-based; for
    /// `from_points` the 1-based point index) inside the working part of the profile.
    NonMonotonic { line: usize },
    /// Anything else (mismatched lengths, non-finite values, spline failure).
    Invalid(String),
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileError::Io(m) => write!(f, "profile: cannot read file: {m}"),
            ProfileError::Parse { line, msg } => write!(f, "profile: line {line}: {msg}"),
            ProfileError::TooFewPoints(n) => write!(
                f,
                "profile: {n} points, at least {MIN_PROFILE_POINTS} are needed"
            ),
            ProfileError::NonMonotonic { line } => write!(
                f,
                "profile: lateral coordinate does not increase strictly at line {line}"
            ),
            ProfileError::Invalid(m) => write!(f, "profile: {m}"),
        }
    }
}

impl std::error::Error for ProfileError {}

/// Parsed table: abscissae and ordinates in metres, plus source line numbers.
struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
    lines: Vec<usize>,
}

fn parse_csv(text: &str) -> Result<Table, ProfileError> {
    let mut t = Table {
        x: Vec::new(),
        y: Vec::new(),
        lines: Vec::new(),
    };
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        if k < 2 {
            continue; // two header lines
        }
        let s = raw.trim();
        if s.is_empty() || s.starts_with('#') {
            continue;
        }
        let mut it = s
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|p| !p.is_empty());
        let mut num = |what: &str| -> Result<f64, ProfileError> {
            let p = it.next().ok_or_else(|| ProfileError::Parse {
                line,
                msg: format!("missing {what} value in {s:?}"),
            })?;
            let v: f64 = p.parse().map_err(|_| ProfileError::Parse {
                line,
                msg: format!("{what} value {p:?} is not a number"),
            })?;
            if !v.is_finite() {
                return Err(ProfileError::Parse {
                    line,
                    msg: format!("{what} value {p:?} is not finite"),
                });
            }
            Ok(v)
        };
        let a = num("first")?;
        let b = num("second")?;
        if it.next().is_some() {
            return Err(ProfileError::Parse {
                line,
                msg: format!("more than two values in {s:?}"),
            });
        }
        t.x.push(a * 1e-3);
        t.y.push(b * 1e-3);
        t.lines.push(line);
    }
    Ok(t)
}

/// Longest strictly increasing run of `x` containing index `key`; error if `must` indices lie
/// outside it. Returns the index range.
fn monotonic_run(
    x: &[f64],
    key: usize,
    must: &[usize],
    lines: &[usize],
) -> Result<(usize, usize), ProfileError> {
    let mut lo = key;
    while lo > 0 && x[lo - 1] < x[lo] {
        lo -= 1;
    }
    let mut hi = key;
    while hi + 1 < x.len() && x[hi + 1] > x[hi] {
        hi += 1;
    }
    for &m in must {
        if m < lo {
            return Err(ProfileError::NonMonotonic { line: lines[lo] });
        }
        if m > hi {
            return Err(ProfileError::NonMonotonic {
                line: lines[hi + 1],
            });
        }
    }
    Ok((lo, hi))
}

/// The continuous representation shared by wheel and rail profiles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Curve {
    spline: CubicSpline,
    /// Resampled knots and (smoothed) values.
    s: Vec<f64>,
    v: Vec<f64>,
}

impl Curve {
    /// Resample on a uniform grid and smooth (file tables).
    fn smoothed(x: &[f64], y: &[f64]) -> Result<Self, ProfileError> {
        let interp = CubicSpline::interpolate(x, y).map_err(ProfileError::Invalid)?;
        let (a, b) = (x[0], x[x.len() - 1]);
        let n = (((b - a) / PROFILE_GRID_STEP).ceil() as usize).max(3);
        let h = (b - a) / n as f64;
        let s: Vec<f64> = (0..=n)
            .map(|i| if i == n { b } else { a + i as f64 * h })
            .collect();
        let v: Vec<f64> = s.iter().map(|&t| interp.eval(t)).collect();
        let spline =
            CubicSpline::smoothing(&s, &v, lambda_for_cutoff(h, PROFILE_SMOOTHING_WAVELENGTH))
                .map_err(ProfileError::Invalid)?;
        let v = spline.knot_values();
        Ok(Self { spline, s, v })
    }

    /// Exact interpolation, keeping uniform knots, resampling others (from_points).
    fn exact(x: &[f64], y: &[f64]) -> Result<Self, ProfileError> {
        let spline = CubicSpline::interpolate(x, y).map_err(ProfileError::Invalid)?;
        if spline.is_uniform() {
            return Ok(Self {
                spline,
                s: x.to_vec(),
                v: y.to_vec(),
            });
        }
        let (a, b) = (x[0], x[x.len() - 1]);
        let n = (((b - a) / PROFILE_GRID_STEP).ceil() as usize).max(3);
        let h = (b - a) / n as f64;
        let s: Vec<f64> = (0..=n)
            .map(|i| if i == n { b } else { a + i as f64 * h })
            .collect();
        let v: Vec<f64> = s.iter().map(|&t| spline.eval(t)).collect();
        let spline = CubicSpline::interpolate(&s, &v).map_err(ProfileError::Invalid)?;
        Ok(Self { spline, s, v })
    }

    /// [`Self::exact`] into `self` for knots on a uniform grid (a worn profile on its
    /// wheel's own knots), reusing its storage: no allocation once it has grown, the same
    /// curve bit for bit. Other knots are resampled as by [`Self::exact`] (allocating).
    fn exact_into(
        &mut self,
        x: &[f64],
        y: &[f64],
        work: &mut SplineWork,
    ) -> Result<(), ProfileError> {
        self.spline
            .interpolate_into(x, y, work)
            .map_err(ProfileError::Invalid)?;
        if !self.spline.is_uniform() {
            *self = Self::exact(x, y)?;
            return Ok(());
        }
        self.s.clear();
        self.s.extend_from_slice(x);
        self.v.clear();
        self.v.extend_from_slice(y);
        Ok(())
    }

    fn check_points(s: &[f64], r: &[f64]) -> Result<(), ProfileError> {
        if s.len() != r.len() {
            return Err(ProfileError::Invalid(format!(
                "{} abscissae but {} ordinates",
                s.len(),
                r.len()
            )));
        }
        if s.len() < MIN_PROFILE_POINTS {
            return Err(ProfileError::TooFewPoints(s.len()));
        }
        for i in 0..s.len() {
            if !s[i].is_finite() || !r[i].is_finite() {
                return Err(ProfileError::Invalid(format!(
                    "non-finite value at point {}",
                    i + 1
                )));
            }
            if i > 0 && s[i] <= s[i - 1] {
                return Err(ProfileError::NonMonotonic { line: i + 1 });
            }
        }
        Ok(())
    }

    #[inline]
    fn curvature(&self, x: f64) -> f64 {
        let (_, d1, d2) = self.spline.eval3(x);
        let q = 1.0 + d1 * d1;
        -d2 / (q * q.sqrt())
    }
}

/// A wheel profile `r(s_w)` (see the module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelProfile {
    curve: Curve,
    /// Largest `s_w` of the source points: the flange back (m).
    flange_back: f64,
}

impl WheelProfile {
    /// Reads a wheel table (mm, two header lines) from a file.
    pub fn from_csv_file(path: &Path) -> Result<Self, ProfileError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ProfileError::Io(format!("{}: {e}", path.display())))?;
        Self::from_csv_str(&text)
    }

    /// Parses a wheel table (mm, two header lines).
    pub fn from_csv_str(text: &str) -> Result<Self, ProfileError> {
        let t = parse_csv(text)?;
        if t.x.len() < MIN_PROFILE_POINTS {
            return Err(ProfileError::TooFewPoints(t.x.len()));
        }
        let n = t.x.len();
        let flange_back = t.x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        // key: the point nearest the taping line; the flange tip (max r) must be in the run
        let key = (0..n)
            .min_by(|&a, &b| t.x[a].abs().total_cmp(&t.x[b].abs()))
            .unwrap_or(0);
        let tip = (0..n)
            .max_by(|&a, &b| t.y[a].total_cmp(&t.y[b]))
            .unwrap_or(0);
        let (lo, hi) = monotonic_run(&t.x, key, &[tip], &t.lines)?;
        if hi + 1 - lo < MIN_PROFILE_POINTS {
            return Err(ProfileError::TooFewPoints(hi + 1 - lo));
        }
        let curve = Curve::smoothed(&t.x[lo..=hi], &t.y[lo..=hi])?;
        Ok(Self { curve, flange_back })
    }

    /// Builds a profile from points in metres, `s` strictly increasing (exact interpolation).
    /// The flange back is taken as the last point.
    pub fn from_points(s: &[f64], r: &[f64]) -> Result<Self, ProfileError> {
        Curve::check_points(s, r)?;
        Ok(Self {
            curve: Curve::exact(s, r)?,
            flange_back: s[s.len() - 1],
        })
    }

    /// [`from_points`](Self::from_points) into `self` (the per-revolution update of a worn
    /// profile on the wheel's own knots): the same profile bit for bit, reusing the storage
    /// and the work vectors `work`, so no allocation once they have grown. On an error `self`
    /// is unchanged.
    pub fn refit_points(
        &mut self,
        s: &[f64],
        r: &[f64],
        work: &mut SplineWork,
    ) -> Result<(), ProfileError> {
        Curve::check_points(s, r)?;
        self.curve.exact_into(s, r, work)?;
        self.flange_back = s[s.len() - 1];
        Ok(())
    }

    /// Like [`from_points`](Self::from_points) but keeping a given flange-back coordinate
    /// (a worn profile keeps the original wheel's flange back).
    pub fn from_points_with_flange_back(
        s: &[f64],
        r: &[f64],
        flange_back: f64,
    ) -> Result<Self, ProfileError> {
        let mut p = Self::from_points(s, r)?;
        p.flange_back = flange_back;
        Ok(p)
    }

    /// A copy with `dr` added to the radius (a wheel of a different diameter on the same
    /// nominal radius, e.g. `dr = -0.001` for 918 mm on a 920 mm nominal).
    pub fn with_radius_offset(&self, dr: f64) -> Self {
        let v: Vec<f64> = self.curve.v.iter().map(|x| x + dr).collect();
        // knots are uniform and strictly increasing: cannot fail
        let curve = Curve::exact(&self.curve.s, &v).unwrap_or_else(|_| self.curve.clone());
        Self {
            curve,
            flange_back: self.flange_back,
        }
    }

    /// `r(s)` (m).
    #[inline]
    pub fn height(&self, s: f64) -> f64 {
        self.curve.spline.eval(s)
    }

    /// `dr/ds`.
    #[inline]
    pub fn slope(&self, s: f64) -> f64 {
        self.curve.spline.deriv(s)
    }

    /// `(r, dr/ds, d2r/ds2)` at once.
    #[inline]
    pub fn eval3(&self, s: f64) -> (f64, f64, f64) {
        self.curve.spline.eval3(s)
    }

    /// Signed curvature of the profile curve (1/m), convex positive: `-r''/(1+r'^2)^(3/2)`.
    #[inline]
    pub fn curvature(&self, s: f64) -> f64 {
        self.curve.curvature(s)
    }

    /// `s` interval covered (m).
    pub fn range(&self) -> (f64, f64) {
        self.curve.spline.range()
    }

    /// The resampled points `(s, r)` (m).
    pub fn points(&self) -> (&[f64], &[f64]) {
        (&self.curve.s, &self.curve.v)
    }

    /// Flange-back coordinate `s_w` (m): the largest `s_w` of the source table.
    pub fn flange_back(&self) -> f64 {
        self.flange_back
    }

    /// Flange tip: `(s, r)` of the largest radius (m), from the resampled points.
    pub fn flange_tip(&self) -> (f64, f64) {
        let (s, v) = self.points();
        let mut k = 0;
        for i in 1..v.len() {
            if v[i] > v[k] {
                k = i;
            }
        }
        (s[k], v[k])
    }
}

/// A rail profile `z(y_r)`, upright (see the module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RailProfile {
    curve: Curve,
}

impl RailProfile {
    /// Reads a rail table (mm, two header lines) from a file.
    pub fn from_csv_file(path: &Path) -> Result<Self, ProfileError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ProfileError::Io(format!("{}: {e}", path.display())))?;
        Self::from_csv_str(&text)
    }

    /// Parses a rail table (mm, two header lines).
    pub fn from_csv_str(text: &str) -> Result<Self, ProfileError> {
        let t = parse_csv(text)?;
        if t.x.len() < MIN_PROFILE_POINTS {
            return Err(ProfileError::TooFewPoints(t.x.len()));
        }
        let n = t.x.len();
        let top = (0..n)
            .max_by(|&a, &b| t.y[a].total_cmp(&t.y[b]))
            .unwrap_or(0);
        let (lo, hi) = monotonic_run(&t.x, top, &[], &t.lines)?;
        if hi + 1 - lo < MIN_PROFILE_POINTS {
            return Err(ProfileError::TooFewPoints(hi + 1 - lo));
        }
        // A fold must lie on a steep side, not across the running surface.
        if (lo > 0 && t.y[lo] > t.y[top] - 5e-3) || (hi + 1 < n && t.y[hi] > t.y[top] - 5e-3) {
            let line = if lo > 0 { t.lines[lo] } else { t.lines[hi + 1] };
            return Err(ProfileError::NonMonotonic { line });
        }
        Ok(Self {
            curve: Curve::smoothed(&t.x[lo..=hi], &t.y[lo..=hi])?,
        })
    }

    /// Builds a profile from points in metres, `y` strictly increasing (exact interpolation).
    pub fn from_points(y: &[f64], z: &[f64]) -> Result<Self, ProfileError> {
        Curve::check_points(y, z)?;
        Ok(Self {
            curve: Curve::exact(y, z)?,
        })
    }

    /// `z(y_r)` (m).
    #[inline]
    pub fn height(&self, y: f64) -> f64 {
        self.curve.spline.eval(y)
    }

    /// `dz/dy_r`.
    #[inline]
    pub fn slope(&self, y: f64) -> f64 {
        self.curve.spline.deriv(y)
    }

    /// `(z, dz/dy, d2z/dy2)` at once.
    #[inline]
    pub fn eval3(&self, y: f64) -> (f64, f64, f64) {
        self.curve.spline.eval3(y)
    }

    /// Signed curvature (1/m), convex positive: `-z''/(1+z'^2)^(3/2)`.
    #[inline]
    pub fn curvature(&self, y: f64) -> f64 {
        self.curve.curvature(y)
    }

    /// `y_r` interval covered (m).
    pub fn range(&self) -> (f64, f64) {
        self.curve.spline.range()
    }

    /// The resampled points `(y_r, z)` (m).
    pub fn points(&self) -> (&[f64], &[f64]) {
        (&self.curve.s, &self.curve.v)
    }
}
