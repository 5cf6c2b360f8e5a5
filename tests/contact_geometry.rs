//! Contact geometry acceptance tests: profile loading errors, symmetry, rolling-radius
//! difference, flange contact at the flangeway clearance, EN 15302 benchmark E1..E9.

use locotrackwear::contact::conicity::{
    equivalent_conicity, equivalent_conicity_harmonic, rolling_radius_difference,
};
use locotrackwear::contact::geometry::{GapMinimum, SearchMemo, WheelRailGeometry};
use locotrackwear::contact::profile::{ProfileError, RailProfile, WheelProfile};
use locotrackwear::contact::{ContactSet, RailPose, WheelsetPose};
use locotrackwear::frame::Side;
use locotrackwear::params::{
    ContactParams, TrackParams, NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZHAI, NORMAL_LAW_ZONE_STRIPS,
};
use std::path::PathBuf;

/// A reference file of `tests/data/` (sources and licences: `tests/data/README.md`).
fn data(rel: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel);
    assert!(p.exists(), "reference data missing: {}", p.display());
    p
}

/// The S1002 source table as shipped in the FMU's resources (`fmu_build/resources/`).
fn shipped_s1002_csv() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources/S1002_wheel.csv")
}

fn default_pair() -> (WheelProfile, RailProfile) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    (
        WheelProfile::from_csv_file(&dir.join("S1002_wheel.csv")).unwrap(),
        RailProfile::from_csv_file(&dir.join("UIC60_rail.csv")).unwrap(),
    )
}

fn default_geometry() -> (WheelRailGeometry, WheelProfile) {
    geometry_with_law(ContactParams::default().normal_law)
}

/// The default pair with the normal-force law `law` (`contact.normal_law`).
fn geometry_with_law(law: i32) -> (WheelRailGeometry, WheelProfile) {
    let (w, r) = default_pair();
    let c = ContactParams {
        normal_law: law,
        ..ContactParams::default()
    };
    let g = WheelRailGeometry::new(r, &w, &c, &TrackParams::default(), 0.625).unwrap();
    (g, w)
}

/// The paper's lobe search (`contact.normal_law = 0`).
fn lobe_geometry() -> (WheelRailGeometry, WheelProfile) {
    geometry_with_law(NORMAL_LAW_ZHAI)
}

fn read_cols(path: &PathBuf) -> Vec<Vec<f64>> {
    let t = std::fs::read_to_string(path).unwrap();
    t.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|v| v.parse::<f64>().unwrap())
                .collect()
        })
        .collect()
}

/// EN 15302 wheel file (y from the taping line, negative towards the flange; z = -r) converted
/// to the shipped CSV frame (s = -y, r = -z, increasing s) and loaded by the normal path.
fn en_wheel(name: &str) -> WheelProfile {
    let mut rows = read_cols(&data(&format!("en15302/RUIC519{name}.dat")));
    rows.reverse();
    let mut csv = String::from("# EN 15302 reference wheel\ny_mm,r_mm\n");
    for r in rows {
        csv.push_str(&format!("{},{}\n", -r[0], -r[1]));
    }
    WheelProfile::from_csv_str(&csv).unwrap()
}

/// EN 15302 rail file (-y the gauge side, 1:20 included) converted to y_r towards the gauge.
fn en_rail() -> RailProfile {
    let mut rows = read_cols(&data("en15302/SUIC519A.dat"));
    rows.reverse();
    let mut csv = String::from("# EN 15302 reference rail\ny_mm,z_mm\n");
    for r in rows {
        csv.push_str(&format!("{},{}\n", -r[0], r[1]));
    }
    RailProfile::from_csv_str(&csv).unwrap()
}

/// EN 15302 E1..E9: delta r against `dr_ce_E*.dat`, equivalent conicity against `ben_E*.dat`.
///
/// Tolerances:
/// - delta r, rms over the tread region |y| <= 5.5 mm, leaving out the grid points next to a
///   contact-point jump of the reference itself (|step| > 1 mm between neighbours: there the
///   jump position decides, not the geometry): <= 0.05 mm;
/// - delta r over the whole grid: median error <= 0.04 mm, and at most 10 % of the points off by
///   more than 0.1 mm (flange onset, where delta r changes by up to 30 mm per mm);
/// - tan gamma_e inside the band of columns 3/4 at every amplitude 1, 2, ..., 6 mm (and 6.5 mm
///   where the grid allows the motion);
/// - the conicity function itself on the reference delta r reproduces column 2 within 0.005
///   (the reference program integrates by Riemann sums on the 0.1 mm grid, coarse at 1 mm
///   amplitude; the file rounds to 0.001).
#[test]
fn en15302_benchmark() {
    let rail = en_rail();
    let track = TrackParams {
        rail_inclination: 0.0,
        gauge: 1.43516,
        ..Default::default()
    };
    let contact = ContactParams {
        flange_back_spacing: 1.360,
        gauge_depth: 0.014,
        ..Default::default()
    };
    let cases = [
        ("A", "A", 0.0),
        ("B", "B", 0.0),
        ("H", "H", 0.0),
        ("I", "I", 0.0),
        ("A", "A", -1e-3),
        ("B", "B", -1e-3),
        ("H", "H", -1e-3),
        ("I", "I", -1e-3),
        ("A", "B", 0.0),
    ];
    let grids = [
        -6.8e-3, -6.8e-3, -6.8e-3, -7.1e-3, -6.8e-3, -6.9e-3, -6.8e-3, -7.1e-3, -6.8e-3,
    ];
    for (k, (rn, ln, dl)) in cases.iter().enumerate() {
        let e = k + 1;
        // right wheel 920 mm, left 920 or 918 mm (radius offset -1 mm) on r0 = 0.46 m
        let right = en_wheel(rn);
        let left = en_wheel(ln).with_radius_offset(*dl);
        let g = WheelRailGeometry::new(rail.clone(), &right, &contact, &track, 0.46).unwrap();
        let refdr: Vec<f64> = std::fs::read_to_string(data(&format!("en15302/dr_ce_E{e}.dat")))
            .unwrap()
            .split_whitespace()
            .map(|v| v.parse::<f64>().unwrap() * 1e-3)
            .collect();
        let n = refdr.len();
        let ys: Vec<f64> = (0..n).map(|i| grids[k] + i as f64 * 1e-4).collect();
        // EN frame: y positive towards the right rail, delta r = r_right - r_left
        let mine: Vec<f64> = ys
            .iter()
            .map(|&y| -rolling_radius_difference(&g, &left, &right, -y))
            .collect();
        let err: Vec<f64> = mine
            .iter()
            .zip(&refdr)
            .map(|(a, b)| (a - b).abs())
            .collect();
        let jump = |i: usize| {
            (i > 0 && (refdr[i] - refdr[i - 1]).abs() > 1e-3)
                || (i + 1 < n && (refdr[i + 1] - refdr[i]).abs() > 1e-3)
        };
        let tread: Vec<f64> = (0..n)
            .filter(|&i| ys[i].abs() <= 5.5e-3 + 1e-9 && !jump(i))
            .map(|i| err[i])
            .collect();
        let rms = (tread.iter().map(|v| v * v).sum::<f64>() / tread.len() as f64).sqrt();
        let mut sorted = err.clone();
        sorted.sort_by(|a, b| a.total_cmp(b));
        let median = sorted[n / 2];
        let big = err.iter().filter(|&&v| v > 1e-4).count();
        println!(
            "E{e}: delta r rms(|y|<=5.5) {:.4} mm over {} pts, median {:.4} mm, {} of {} pts > 0.1 mm",
            rms * 1e3,
            tread.len(),
            median * 1e3,
            big,
            n
        );
        assert!(rms <= 0.05e-3, "E{e}: rms {rms}");
        assert!(median <= 0.04e-3, "E{e}: median {median}");
        assert!(big * 10 <= n, "E{e}: {big} points off by > 0.1 mm");
        // own delta r on a wider grid (-8.5..8.5 mm) so that the motion at 6.5 mm amplitude
        // stays inside it even for the asymmetric cases (the reference grid is too short there)
        let wide_y: Vec<f64> = (-85..=85).map(|i| i as f64 * 1e-4).collect();
        let wide: Vec<f64> = wide_y
            .iter()
            .map(|&y| -rolling_radius_difference(&g, &left, &right, -y))
            .collect();
        let ben = read_cols(&data(&format!("en15302/ben_E{e}.dat")));
        for row in &ben {
            let amp_mm = row[0];
            let tenths = (amp_mm * 10.0).round() as i64;
            if tenths % 10 != 0 && tenths != 65 {
                continue;
            }
            let a = amp_mm * 1e-3;
            let c = equivalent_conicity(&wide_y, &wide, a);
            let own_on_ref = equivalent_conicity(&ys, &refdr, a);
            println!(
                "   a = {amp_mm:.1} mm: tan g_e {c:.4} (ref {:.3}, band {:.3}..{:.3}; this method on the reference delta r {own_on_ref:.4})",
                row[1], row[3], row[2]
            );
            assert!(
                c >= row[3] - 1e-9 && c <= row[2] + 1e-9,
                "E{e} a={amp_mm}: {c} outside {}..{}",
                row[3],
                row[2]
            );
            assert!(
                own_on_ref.is_nan() || (own_on_ref - row[1]).abs() <= 0.005,
                "E{e} a={amp_mm}: method {own_on_ref} vs {}",
                row[1]
            );
        }
    }
}

#[test]
fn malformed_profiles_give_the_right_error() {
    let hdr = "# test\ny_mm,r_mm\n";
    // non-numeric value on the 4th line of the text
    let t = format!("{hdr}0,0\n1,abc\n2,0\n3,0\n");
    match WheelProfile::from_csv_str(&t) {
        Err(ProfileError::Parse { line, .. }) => assert_eq!(line, 4),
        other => panic!("expected Parse, got {other:?}"),
    }
    // missing second column
    let t = format!("{hdr}0,0\n1\n2,0\n3,0\n");
    assert!(matches!(
        RailProfile::from_csv_str(&t),
        Err(ProfileError::Parse { line: 4, .. })
    ));
    // too few points
    let t = format!("{hdr}0,0\n1,0\n2,0\n");
    assert!(matches!(
        WheelProfile::from_csv_str(&t),
        Err(ProfileError::TooFewPoints(3))
    ));
    assert!(matches!(
        RailProfile::from_points(&[0.0, 1.0], &[0.0, 0.0]),
        Err(ProfileError::TooFewPoints(2))
    ));
    // non-monotonic inside the working part (between taping line and flange tip), line 6
    let t = format!("{hdr}-0.002,0\n0,0\n0.001,1\n0.0005,2\n0.003,5\n0.004,0\n");
    match WheelProfile::from_csv_str(&t) {
        Err(ProfileError::NonMonotonic { line }) => assert_eq!(line, 6),
        other => panic!("expected NonMonotonic, got {other:?}"),
    }
    // a fold across the rail crown is an error
    let t = "# r\ny_mm,z_mm\n-10,-5\n-7,-3\n-5,-1\n-2,-0.2\n0,0\n-1,-0.1\n5,-1\n10,-5\n";
    assert!(matches!(
        RailProfile::from_csv_str(t),
        Err(ProfileError::NonMonotonic { line: 8 })
    ));
    // while a fold on a steep side (more than 5 mm below the crown) is cut off
    let t = "# r\ny_mm,z_mm\n-10,-5\n-7,-3\n-5,-1\n-2,-0.2\n0,0\n2,-0.2\n5,-1\n10,-8\n9.9,-9\n";
    let rp = RailProfile::from_csv_str(t).unwrap();
    assert!((rp.range().1 - 0.010).abs() < 1e-12);
    // from_points requires strictly increasing s
    assert!(matches!(
        WheelProfile::from_points(&[0.0, 1e-3, 1e-3, 2e-3], &[0.0; 4]),
        Err(ProfileError::NonMonotonic { line: 3 })
    ));
    // missing file
    assert!(matches!(
        WheelProfile::from_csv_file(std::path::Path::new("/nonexistent/w.csv")),
        Err(ProfileError::Io(_))
    ));
    // the error messages say what is wrong
    let e = WheelProfile::from_csv_str(&format!("{hdr}0,0\n1,x\n2,0\n3,0\n")).unwrap_err();
    assert!(e.to_string().contains("line 4"), "{e}");
}

#[test]
fn worn_profile_round_trip_and_shipped_tables() {
    // points() -> from_points() reproduces the profile (tolerance 1e-15 m on the knots, 1e-12
    // between them), so the wear module can rebuild a worn profile without drift.
    let (w, r) = default_pair();
    let (s, v) = w.points();
    let w2 = WheelProfile::from_points_with_flange_back(s, v, w.flange_back()).unwrap();
    for k in 0..2000 {
        let x = -0.055 + k as f64 * 6e-5;
        assert!((w.height(x) - w2.height(x)).abs() < 1e-12);
        assert!((w.slope(x) - w2.slope(x)).abs() < 1e-9);
    }
    // smoothing stays close to the source points (tolerance 5 um in the working part, where
    // the profile is C1 and not near-vertical)
    let text = std::fs::read_to_string(shipped_s1002_csv()).unwrap();
    for l in text.lines().skip(2) {
        let mut it = l.split(',').map(|v| v.parse::<f64>().unwrap() * 1e-3);
        let (x, y) = (it.next().unwrap(), it.next().unwrap());
        if x > -0.055 && x < 0.062 {
            assert!(
                (w.height(x) - y).abs() < 5e-6,
                "S1002 at {x}: {} vs {y}",
                w.height(x)
            );
        }
    }
    // all four shipped tables load; flange tip 28 mm (within 0.05 mm after smoothing),
    // flange back 70 mm; rail crowns at 0
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    for name in ["S1002_wheel.csv", "LMA_wheel.csv"] {
        let w = WheelProfile::from_csv_file(&dir.join(name)).unwrap();
        assert!(
            (w.flange_tip().1 - 0.028).abs() < 5e-5,
            "{name} tip {:?}",
            w.flange_tip()
        );
        assert!((w.flange_back() - 0.070).abs() < 1e-9);
    }
    for name in ["UIC60_rail.csv", "CHN60N_rail.csv"] {
        let rr = RailProfile::from_csv_file(&dir.join(name)).unwrap();
        assert!(
            rr.height(0.0).abs() < 2e-5,
            "{name}: crown {}",
            rr.height(0.0)
        );
        // crown radius: UIC60 R300, 60N R200 (curvature within 2 %)
        let want = if name.starts_with("UIC") {
            1.0 / 0.3
        } else {
            1.0 / 0.2
        };
        assert!(
            (rr.curvature(0.0) - want).abs() < 0.02 * want,
            "{name}: {}",
            rr.curvature(0.0)
        );
    }
    assert!(r.range().0 < -0.036 && r.range().1 > 0.036);
}

fn lower_to(
    g: &WheelRailGeometry,
    side: Side,
    w: &WheelProfile,
    mut ws: WheelsetPose,
    pen: f64,
) -> WheelsetPose {
    // lower the wheelset until this wheel's deepest normal penetration is `pen`
    for _ in 0..60 {
        let gap = g.min_gap(side, w, &ws, &RailPose::default());
        let (c, _) = g.rigid_contact(side, w, &ws, &RailPose::default()).unwrap();
        ws.z -= (gap + pen) / c.angle.cos().max(0.2);
        if (gap + pen).abs() < 1e-12 {
            break;
        }
    }
    ws
}

#[test]
fn symmetric_wheelset_gives_equal_contacts() {
    // Centred wheelset, 50 um penetration: left and right contacts mirror each other
    // (tolerance 1e-12 m / 1e-12 rad), for both shipped pairs.
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu_build/resources");
    let pairs = [
        ("S1002_wheel.csv", "UIC60_rail.csv", 0.014, 1.360),
        ("LMA_wheel.csv", "CHN60N_rail.csv", 0.016, 1.353),
    ];
    for (wn, rn, depth, fbs) in pairs {
        let w = WheelProfile::from_csv_file(&dir.join(wn)).unwrap();
        let r = RailProfile::from_csv_file(&dir.join(rn)).unwrap();
        let c = ContactParams {
            gauge_depth: depth,
            flange_back_spacing: fbs,
            ..Default::default()
        };
        let g = WheelRailGeometry::new(r, &w, &c, &TrackParams::default(), 0.625).unwrap();
        // z = 0 is the touching reference: zero gap (1e-12 m)
        let ws = WheelsetPose::default();
        for side in Side::BOTH {
            assert!(g.min_gap(side, &w, &ws, &RailPose::default()).abs() < 1e-12);
        }
        let ws = WheelsetPose {
            z: -5e-5,
            ..Default::default()
        };
        let (mut l, mut rr) = (ContactSet::default(), ContactSet::default());
        g.search(Side::Left, &w, &ws, &RailPose::default(), &mut l);
        g.search(Side::Right, &w, &ws, &RailPose::default(), &mut rr);
        // S1002 on UIC60 1:40 centred is nearly conformal on the tread: two lobes (taping line
        // and 7.7 mm inboard) in one penetration zone; LMA on CHN60N has one
        assert_eq!(l.count, rr.count);
        assert!(l.count >= 1);
        for (a, b) in l.as_slice().iter().zip(rr.as_slice()) {
            assert!((a.rolling_radius - b.rolling_radius).abs() < 1e-12);
            assert!((a.angle - b.angle).abs() < 1e-12);
            assert!((a.penetration - b.penetration).abs() < 1e-12);
            assert!((a.y + b.y).abs() < 1e-12 && (a.z - b.z).abs() < 1e-12);
            assert!((a.rail_lever_y + b.rail_lever_y).abs() < 1e-12);
        }
        let a = l
            .as_slice()
            .iter()
            .cloned()
            .max_by(|p, q| p.penetration.total_cmp(&q.penetration))
            .unwrap();
        println!(
            "{wn}/{rn}: {} contacts; deepest r {:.6} m, angle {:.5} rad, s_w {:.2} mm, pen {:.2} um",
            l.count,
            a.rolling_radius,
            a.angle,
            a.s_wheel * 1e3,
            a.penetration * 1e6
        );
        // deepest contact near the taping line on the crown, small positive angle (tread)
        assert!(a.s_wheel.abs() < 0.01 && a.angle > 0.0 && a.angle < 0.1);
        let mut minima = [GapMinimum::default(); 16];
        let n = g.gap_minima(Side::Left, &w, &ws, &RailPose::default(), &mut minima);
        let deepest = minima[..n].iter().map(|m| -m.gap).fold(0.0, f64::max);
        if l.count == 1 {
            // one lobe: 50 um along the vertical -> ~50 um normal (cos of a small angle), 0.1 %
            assert!((a.penetration - 5e-5).abs() < 5e-8, "{}", a.penetration);
        } else {
            // lobes of one zone share their col: every lobe keeps less than its full depth,
            // and the Hertz sum stays above the law's lower bound 2^-0.5 of the deepest lobe
            // alone (two equal lobes over a flat col)
            let shares: f64 = l.as_slice().iter().map(|c| c.penetration.powf(1.5)).sum();
            let full: f64 = minima[..n]
                .iter()
                .map(|m| (-m.gap).max(0.0).powf(1.5))
                .sum();
            let ratio = shares / deepest.powf(1.5);
            println!("  Hertz sum of the lobes / deepest lobe alone: {ratio:.4}");
            assert!(ratio > 0.5f64.sqrt() && shares < full * 0.9999);
            assert!(a.penetration < deepest);
        }
    }
}

#[test]
fn rolling_radius_difference_is_odd() {
    // identical wheels: delta r(-y) = -delta r(y) within 1e-10 m, |y| <= 10 mm; delta r > 0 for y > 0
    let (g, w) = default_geometry();
    for i in 1..=100 {
        let y = i as f64 * 1e-4;
        let (p, m) = (
            rolling_radius_difference(&g, &w, &w, y),
            rolling_radius_difference(&g, &w, &w, -y),
        );
        assert!((p + m).abs() < 1e-10, "y {y}: {p} {m}");
        assert!(p > 0.0);
    }
    assert!(rolling_radius_difference(&g, &w, &w, 0.0).abs() < 1e-12);
}

#[test]
fn default_pair_conicity() {
    // S1002 / UIC60 1:40, gauge 1435 mm: tan g_e at 3 mm expected about 0.15..0.2 (typical
    // published values for this new pair lie in 0.15..0.20)
    let (g, w) = default_geometry();
    let ys: Vec<f64> = (-90..=90).map(|i| i as f64 * 1e-4).collect();
    let dr: Vec<f64> = ys
        .iter()
        .map(|&y| rolling_radius_difference(&g, &w, &w, y))
        .collect();
    for a in [1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3] {
        println!(
            "S1002/UIC60: a {:.0} mm: tan g_e {:.4} (harmonic linearisation {:.4})",
            a * 1e3,
            equivalent_conicity(&ys, &dr, a),
            equivalent_conicity_harmonic(&ys, &dr, a)
        );
    }
    let c3 = equivalent_conicity(&ys, &dr, 3e-3);
    assert!(c3 > 0.15 && c3 < 0.2, "{c3}");
}

/// Flange contact appears at the flangeway clearance.
///
/// Independent estimate from the raw tables and the track numbers alone: with the tread on the
/// rail top, the flange face at `r = +14 mm` (the gauge measuring depth) meets the gauge point
/// when `y_exp = (gauge - flange_back_spacing) / 2 - (s_fb - s_14)`, `s_fb - s_14` the flange
/// thickness at 14 mm (linear interpolation of the CSV points). The first flange contact lies a
/// little higher on the gauge corner, where the faces are closer, so the geometry must find
/// `y_exp - 1 mm <= y_flange <= y_exp + 0.2 mm` (the 0.2 mm for the tread-height differences).
/// Two-point contact: at the jump of the rigid contact point the search returns two points.
#[test]
fn flange_contact_at_flangeway_clearance() {
    let (g, w) = default_geometry();
    let text = std::fs::read_to_string(shipped_s1002_csv()).unwrap();
    let pts: Vec<(f64, f64)> = text
        .lines()
        .skip(2)
        .map(|l| {
            let mut it = l.split(',').map(|v| v.parse::<f64>().unwrap());
            (it.next().unwrap(), it.next().unwrap())
        })
        .collect();
    let tip = (0..pts.len())
        .max_by(|&a, &b| pts[a].1.total_cmp(&pts[b].1))
        .unwrap();
    let s_fb = pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let mut s14 = f64::NAN;
    for i in (1..=tip).rev() {
        let ((s0, r0), (s1, r1)) = (pts[i - 1], pts[i]);
        if r0 <= 14.0 && r1 > 14.0 {
            s14 = s0 + (14.0 - r0) / (r1 - r0) * (s1 - s0);
            break;
        }
    }
    let (track, contact) = (TrackParams::default(), ContactParams::default());
    let y_exp = 0.5 * (track.gauge - contact.flange_back_spacing) - (s_fb - s14) * 1e-3;
    // geometry: the rigid contact of the left wheel jumps onto the flange flank (contact
    // angle > 1 rad; S1002/UIC60 first jumps from the tread to the flange root near 5 mm)
    let on_flange = |y: f64| {
        let ws = WheelsetPose {
            y,
            ..Default::default()
        };
        g.rigid_contact(Side::Left, &w, &ws, &RailPose::default())
            .unwrap()
            .0
            .angle
            > 1.0
    };
    assert!(!on_flange(0.0) && on_flange(8e-3));
    let (mut a, mut b) = (0.0, 8e-3);
    while b - a > 1e-8 {
        let m = 0.5 * (a + b);
        if on_flange(m) {
            b = m;
        } else {
            a = m;
        }
    }
    let y_f = 0.5 * (a + b);
    println!(
        "flange thickness at 14 mm {:.3} mm, y_exp {:.3} mm, flange contact at y = {:.3} mm",
        s_fb - s14,
        y_exp * 1e3,
        y_f * 1e3
    );
    assert!(y_f >= y_exp - 1e-3 && y_f <= y_exp + 0.2e-3);
    // two-point contact: where the rigid contact point jumps from the tread to the flange
    // root (S1002/UIC60 1:40, about 5.3 mm), both minima touch at once; with 50 um penetration the search returns
    // both, 0.5 mm before the jump only one.
    let s_at = |y: f64| {
        let ws = WheelsetPose {
            y,
            ..Default::default()
        };
        g.rigid_contact(Side::Left, &w, &ws, &RailPose::default())
            .unwrap()
            .0
            .s_wheel
    };
    // start at 3 mm: the tread contact of this pair also has a small jump near the centre
    let mut y0 = 3e-3;
    while s_at(y0 + 5e-5) - s_at(y0) < 3e-3 {
        y0 += 5e-5;
        assert!(y0 < y_f, "no contact-point jump before the flange contact");
    }
    let (mut a, mut b) = (y0, y0 + 5e-5);
    let s_lo = s_at(a);
    while b - a > 1e-9 {
        let m = 0.5 * (a + b);
        if s_at(m) - s_lo < 3e-3 {
            a = m;
        } else {
            b = m;
        }
    }
    let y_j = 0.5 * (a + b);
    let mut out = ContactSet::default();
    let ws = lower_to(
        &g,
        Side::Left,
        &w,
        WheelsetPose {
            y: y_j,
            ..Default::default()
        },
        5e-5,
    );
    g.search(Side::Left, &w, &ws, &RailPose::default(), &mut out);
    println!("contact-point jump at y = {:.3} mm:", y_j * 1e3);
    for p in out.as_slice() {
        println!(
            "  s_w {:.2} mm, angle {:.3} rad, penetration {:.1} um, r {:.5} m",
            p.s_wheel * 1e3,
            p.angle,
            p.penetration * 1e6,
            p.rolling_radius
        );
    }
    assert_eq!(out.count, 2);
    assert!(out.points[1].s_wheel - out.points[0].s_wheel > 3e-3);
    assert!(out
        .points
        .iter()
        .take(2)
        .all(|p| p.penetration > 0.0 && p.penetration <= 5e-5 + 1e-9));
    let ws = lower_to(
        &g,
        Side::Left,
        &w,
        WheelsetPose {
            y: y_j - 0.5e-3,
            ..Default::default()
        },
        5e-5,
    );
    g.search(Side::Left, &w, &ws, &RailPose::default(), &mut out);
    assert_eq!(out.count, 1);
    // beyond the flange contact the flank carries the load at a steep angle
    let ws = lower_to(
        &g,
        Side::Left,
        &w,
        WheelsetPose {
            y: y_f + 0.3e-3,
            ..Default::default()
        },
        5e-5,
    );
    g.search(Side::Left, &w, &ws, &RailPose::default(), &mut out);
    assert!(out.as_slice().iter().any(|p| p.angle > 1.0));
}

/// Yaw: the trace-line search against an independent brute-force minimum of the gap over the
/// 3-D wheel surface (grid of circles and angles). Yaw 20 mrad, roll 3 mrad, y = 3 mm, rail
/// inclination 1/40. Tolerances: vertical gap 0.2 um, contact x 0.2 mm, s_w 0.3 mm (brute-force
/// grid 0.02 mm x 0.1 mrad; the gap is flat near its minimum so the position is less sharp).
#[test]
fn yawed_wheelset_matches_brute_force_surface_minimum() {
    let (g, w) = default_geometry();
    let track = TrackParams::default();
    let (yaw, roll, y) = (0.02, 0.003, 3e-3);
    let ws = WheelsetPose {
        y,
        z: 0.0,
        roll,
        yaw,
    };
    for side in Side::BOTH {
        let sg = side.sigma();
        let (c, dz) = g
            .rigid_contact(side, &w, &ws, &RailPose::default())
            .unwrap();
        let ws = WheelsetPose { z: ws.z + dz, ..ws };
        // brute force in the track frame: wheelset centre (0, y, z_ref), axes rotated by
        // R_z(yaw) R_x(roll); a wheel point at axle coordinate l = sigma (b_t - s), radius R,
        // angle th from the downward vertical: p = C + l e2 + R (-cos th e3 + sin th e1)
        let (sp, cp) = yaw.sin_cos();
        let (sf, cf) = f64::sin_cos(roll);
        let e1 = [cp, sp, 0.0];
        let e2 = [-sp * cf, cp * cf, sf];
        let e3 = [sp * sf, -cp * sf, cf];
        let (tc_y, tc_z) = g.rail_torsion_centre(side);
        // rail frame of this side: u towards the track centre; inclination rotates the head
        // top towards the centre: track (y, z) -> rail (u, w) about the torsion centre
        let beta = track.rail_inclination;
        let to_rail = |py: f64, pz: f64| {
            let (dy, dz) = (py - tc_y, pz - tc_z);
            let de = -sg * dy; // towards the centre
                               // the rail axis is tilted by beta towards the centre: rotate back by +beta
            let u = de * beta.cos() - dz * beta.sin();
            let wv = de * beta.sin() + dz * beta.cos() - track.h_torsion_centre;
            (u, wv)
        };
        let mut best = (f64::INFINITY, 0.0, 0.0);
        let s_c = c.s_wheel;
        let b_t = g.taping_line_semi_spacing();
        for i in -250..=250 {
            let s = s_c + i as f64 * 2e-5;
            let big_r = g.nominal_radius() + w.height(s);
            let l = sg * (b_t - s);
            for j in -600..=600 {
                let th = j as f64 * 1e-4;
                let (st, ct) = th.sin_cos();
                let p: Vec<f64> = (0..3)
                    .map(|k| l * e2[k] + big_r * (-ct * e3[k] + st * e1[k]))
                    .collect();
                let (px, py, pz) = (p[0], p[1] + y, p[2] + g.reference_height() + ws.z);
                let (u, wv) = to_rail(py, pz);
                let gap = wv - g.rail().height(u);
                if gap < best.0 {
                    best = (gap, px, s);
                }
            }
        }
        let vgap = -c.penetration / ((c.angle - beta).cos());
        println!(
            "{side:?}: search gap {:.4} um x {:.3} mm s_w {:.3} mm | brute force gap {:.4} um x {:.3} mm s_w {:.3} mm",
            vgap * 1e6,
            c.x * 1e3,
            c.s_wheel * 1e3,
            best.0 * 1e6,
            best.1 * 1e3,
            best.2 * 1e3
        );
        assert!((vgap - best.0).abs() < 2e-7);
        assert!((c.x - best.1).abs() < 2e-4);
        assert!((c.s_wheel - best.2).abs() < 3e-4);
        // the contact is not at the axle's plane: the wheel's place on the yawed axle
        // (-l sin yaw, about -/+15 mm) plus the trace-line shift
        assert!((c.x - (-sg * b_t * yaw)).abs() > 1e-5);
    }
}

/// Rail displacement: moving the rail section by (d_y, d_z) is the same as moving the wheelset
/// by (-d_y, -d_z) (translation invariance; tolerance 1e-12 m / rad on every field except the
/// rail lever arms, which follow the rail). With a rolled rail the contact angle equals the
/// wheel profile angle at the contact (parallel tangents; tolerance 1e-6 rad).
#[test]
fn rail_pose_is_consistent_with_wheelset_pose() {
    // the lobe search: a contact is a point of the gap (the zones' angle is a patch's mean)
    let (g, w) = lobe_geometry();
    let (mut a, mut b) = (ContactSet::default(), ContactSet::default());
    for side in Side::BOTH {
        let rail = RailPose {
            y: 0.7e-3,
            z: -0.2e-3,
            roll: 0.0,
        };
        let ws = WheelsetPose {
            y: 2e-3,
            z: -0.25e-3,
            roll: 0.0,
            yaw: 3e-3,
        };
        g.search(side, &w, &ws, &rail, &mut a);
        let ws2 = WheelsetPose {
            y: ws.y - rail.y,
            z: ws.z - rail.z,
            ..ws
        };
        g.search(side, &w, &ws2, &RailPose::default(), &mut b);
        assert_eq!(a.count, b.count);
        assert!(a.count >= 1);
        for (p, q) in a.as_slice().iter().zip(b.as_slice()) {
            assert!((p.penetration - q.penetration).abs() < 1e-12);
            assert!((p.angle - q.angle).abs() < 1e-12);
            assert!((p.s_wheel - q.s_wheel).abs() < 1e-9);
            assert!(
                (p.x - q.x).abs() < 1e-12 && (p.y - q.y).abs() < 1e-12 && (p.z - q.z).abs() < 1e-12
            );
            assert!((p.rail_lever_y - q.rail_lever_y).abs() < 1e-12);
        }
        // rail roll: at the contact both tangents are (nearly) parallel, so the angle derived
        // from the rolled rail equals the wheel's own profile angle atan(r'(s_w)) (wheelset not
        // rolled or yawed); a wrong roll sign would show as a 2 t = 4e-3 rad mismatch
        for t in [-2e-3, 2e-3] {
            let ws = WheelsetPose {
                y: 1e-3,
                z: -0.1e-3,
                ..Default::default()
            };
            g.search(
                side,
                &w,
                &ws,
                &RailPose {
                    roll: t,
                    ..Default::default()
                },
                &mut b,
            );
            assert!(b.count >= 1);
            for p in b.as_slice() {
                let wheel_angle = w.slope(p.s_wheel).atan();
                // the stationary point of the normal gap differs from parallel tangents by
                // g z_r' z_r'' / (1 + z_r'^2) (1e-4 rad at this 0.1 mm penetration)
                assert!(
                    (p.angle - wheel_angle).abs() < 5e-4,
                    "{side:?} roll {t}: {} vs {wheel_angle}",
                    p.angle
                );
            }
        }
        // the torsion centre lies 82 mm below the crown, inboard of the gauge point
        let (tc_y, tc_z) = g.rail_torsion_centre(side);
        assert!(
            (tc_z + 0.082).abs() < 1e-3
                && side.sigma() * tc_y > 0.7175
                && side.sigma() * tc_y < 0.76
        );
    }
}

/// Resultant normal force direction sum (track frame y, z) of one wheel at lateral position
/// `y`, lowered `depth` below its touching height: `sum pen^1.5 n` (the Hertz-type laws'
/// shape), or with the Kik-Piotrowski zones `sum N n` of the patches' forces; and the number
/// of contacts.
fn resultant_at(
    g: &WheelRailGeometry,
    w: &WheelProfile,
    side: Side,
    rail: &RailPose,
    y: f64,
    depth: f64,
) -> ([f64; 2], usize) {
    let ws0 = WheelsetPose {
        y,
        z: 0.0,
        roll: 0.0,
        yaw: 2e-3,
    };
    let (_, dz) = g.rigid_contact(side, w, &ws0, rail).unwrap();
    let ws = WheelsetPose {
        z: dz - depth,
        ..ws0
    };
    let mut set = ContactSet::default();
    g.search(side, w, &ws, rail, &mut set);
    let mut f = [0.0, 0.0];
    for c in set.as_slice() {
        let n = if c.semi_hertz.normal > 0.0 {
            c.semi_hertz.normal
        } else {
            c.penetration.powf(1.5)
        };
        let (sd, cd) = c.angle.sin_cos();
        f[0] += n * (-side.sigma() * sd);
        f[1] += n * cd;
    }
    (f, set.count)
}

/// Largest relative change of the resultant between neighbouring positions `y0 + k dy` at
/// `depth` below the touching height, and where; panics where the wheel has no contact (the
/// resultant would be zero).
#[allow(clippy::too_many_arguments)]
fn largest_jump_at(
    g: &WheelRailGeometry,
    w: &WheelProfile,
    side: Side,
    rail: &RailPose,
    y0: f64,
    dy: f64,
    n: usize,
    depth: f64,
) -> (f64, f64) {
    let mut prev = resultant_at(g, w, side, rail, y0, depth).0;
    let (mut worst, mut at) = (0.0, y0);
    for k in 1..=n {
        let y = y0 + k as f64 * dy;
        let (f, count) = resultant_at(g, w, side, rail, y, depth);
        assert!(count > 0, "no contact at y = {:.4} mm", y * 1e3);
        let d = ((f[0] - prev[0]).hypot(f[1] - prev[1])) / f[0].hypot(f[1]);
        if d > worst {
            worst = d;
            at = y;
        }
        prev = f;
    }
    (worst, at)
}

/// The lobe search (laws 0 and 1): the normal contact is continuous in the pose across the S1002 flange root / flank
/// transition on a rolled, displaced rail (the state of the leading outer wheel on the R300
/// arc on flexible track): the resultant of the contact forces changes steeply there (the
/// contact runs over the conformal zone within microns) but its largest step-to-step change
/// shrinks with the step (a jump would stay). Wheelset 4..8.5 mm from the rail in 2 um steps,
/// then 40 um around the steepest place in 2 um and 0.25 um steps.
#[test]
fn normal_contact_is_continuous_across_flange_root_and_flank() {
    let (g, w) = lobe_geometry();
    for side in Side::BOTH {
        let sg = side.sigma();
        let rail = RailPose {
            y: sg * 1.75e-3,
            z: 0.0,
            roll: -sg * 6.5e-3,
        };
        let dir = sg;
        let (coarse, at) = largest_jump_at(
            &g,
            &w,
            side,
            &rail,
            rail.y + dir * 4e-3,
            dir * 2e-6,
            2250,
            1e-4,
        );
        let y0 = at - dir * 20e-6;
        let (j2, _) = largest_jump_at(&g, &w, side, &rail, y0, dir * 2e-6, 20, 1e-4);
        let (j025, _) = largest_jump_at(&g, &w, side, &rail, y0, dir * 0.25e-6, 160, 1e-4);
        println!(
            "{side:?}: steepest at y = {:.4} mm: relative change {coarse:.4} per 2 um, {j2:.4} per 2 um, {j025:.4} per 0.25 um",
            at * 1e3
        );
        assert!(
            j2 > 0.0 && j025 < 0.3 * j2,
            "not continuous: {j025} vs {j2}"
        );
    }
}

/// The Kik-Piotrowski zones are continuous in the pose from the tread over the flange root to
/// the flank (wheelset 0..9 mm from the centre, 50 and 100 um below touching, centred rail and
/// the displaced, rolled rail of the R300 arc): the wheel never loses its contact, and at the
/// steepest place the largest change per 0.25 um stays well below the change per 2 um (a jump
/// would stay; measured 0.13..0.36 of it). Before the zones' blends, the tread and flange-root
/// zones merging at 5.17 mm made a 26 % jump, and a missed flank minimum at 7.65 mm (50 um)
/// dropped the force to zero.
#[test]
fn kik_piotrowski_zones_are_continuous_from_tread_to_flank() {
    // one pressure amplitude per zone (2) and one per strip by collocation (3)
    for law in [NORMAL_LAW_KIK_PIOTROWSKI, NORMAL_LAW_ZONE_STRIPS] {
        println!("contact.normal_law = {law}");
        zones_are_continuous_from_tread_to_flank(law);
    }
}

fn zones_are_continuous_from_tread_to_flank(law: i32) {
    let (g, w) = geometry_with_law(law);
    let side = Side::Left;
    let sg = side.sigma();
    for (ry, roll) in [(0.0, 0.0), (1.75e-3, 6.5e-3)] {
        let rail = RailPose {
            y: sg * ry,
            z: 0.0,
            roll: -sg * roll,
        };
        for depth in [0.05e-3, 0.1e-3] {
            let (coarse, at) = largest_jump_at(&g, &w, side, &rail, rail.y, sg * 2e-6, 4500, depth);
            let y0 = at - sg * 20e-6;
            let (j2, _) = largest_jump_at(&g, &w, side, &rail, y0, sg * 2e-6, 20, depth);
            let (j025, _) = largest_jump_at(&g, &w, side, &rail, y0, sg * 0.25e-6, 160, depth);
            println!(
                "rail {ry} m, {roll} rad, {depth} m below touching: steepest at {:.4} mm, \
                 {coarse:.4} per 2 um, then {j2:.4} per 2 um and {j025:.4} per 0.25 um",
                (at - rail.y) * 1e3
            );
            assert!(
                j2 > 0.0 && j025 < 0.5 * j2,
                "not continuous: {j025} vs {j2}"
            );
        }
    }
}

/// The penetration is a potential-consistent gap: its derivative with respect to a rail
/// translation is the contact normal `n = (-sigma sin(delta), cos(delta))` and with respect to
/// a wheelset translation `-n` (envelope theorem for the normal gap; the neglected term is of
/// order penetration x rail curvature, about 2 % at the 13 mm gauge corner), at 0.1 mm below
/// the touching height, tread to flange (central differences of 1e-7 m). Only where the
/// contact is the single lobe of its zone: lobes that share a col exchange penetration as the
/// pose changes (centred S1002, yawed: d/dy 0.069 against n_y -0.024), see the geometry doc.
#[test]
fn penetration_derivative_is_the_contact_normal() {
    let (g, w) = default_geometry();
    let mut a = ContactSet::default();
    let mut b = ContactSet::default();
    let mut checked = 0;
    for side in Side::BOTH {
        let sg = side.sigma();
        for y in [0.0, 3e-3, 6e-3, 7e-3, 8e-3] {
            let ws0 = WheelsetPose {
                y: sg * y,
                z: 0.0,
                roll: 0.0,
                yaw: 2e-3,
            };
            let r0 = RailPose::default();
            let (_, dz) = g.rigid_contact(side, &w, &ws0, &r0).unwrap();
            let ws = WheelsetPose {
                z: dz - 1e-4,
                ..ws0
            };
            g.search(side, &w, &ws, &r0, &mut a);
            if a.count != 1 {
                continue;
            }
            checked += 1;
            // the main (deepest) contact
            let c = *a
                .as_slice()
                .iter()
                .max_by(|p, q| p.penetration.total_cmp(&q.penetration))
                .unwrap();
            let (sd, cd) = c.angle.sin_cos();
            let n = [-sg * sd, cd];
            let eps = 1e-7;
            let pen_near = |set: &ContactSet| {
                set.as_slice()
                    .iter()
                    .min_by(|p, q| {
                        (p.s_wheel - c.s_wheel)
                            .abs()
                            .total_cmp(&(q.s_wheel - c.s_wheel).abs())
                    })
                    .unwrap()
                    .penetration
            };
            for k in 0..2 {
                let mut d = [0.0; 2];
                for (j, sgn) in [(0, 1.0), (1, -1.0)] {
                    let mut rp = r0;
                    let mut wp = ws;
                    if k == 0 {
                        rp.y += sgn * eps;
                        wp.y += sgn * eps;
                    } else {
                        rp.z += sgn * eps;
                        wp.z += sgn * eps;
                    }
                    g.search(side, &w, &ws, &rp, &mut b);
                    d[0] += sgn * pen_near(&b) / (2.0 * eps);
                    g.search(side, &w, &wp, &r0, &mut b);
                    d[1] += sgn * pen_near(&b) / (2.0 * eps);
                    let _ = j;
                }
                assert!(
                    (d[0] - n[k]).abs() < 0.03 && (d[1] + n[k]).abs() < 0.03,
                    "{side:?} y {y}: d/d{} rail {} wheelset {} normal {}",
                    ["y", "z"][k],
                    d[0],
                    d[1],
                    n[k]
                );
            }
        }
    }
    assert!(checked >= 6, "only {checked} single-lobe poses");
}

/// The Kik-Piotrowski zones have no steep blend from the centred tread to the flange root
/// (wheelset 0..6.3 mm from the centre in 4 um steps, 50, 120 and 300 um below touching, on
/// the centred rail, yaw 2 mrad): the resultant changes by less than 3 % per 4 um (measured
/// 2.4, 1.4 and 0.9 %; the largest where the tread and flange-root zones merge, 5.17 mm). The
/// flank's engagement beyond 6.4 mm is steep by geometry (the conformal zone closes within
/// 50 um) and is left out. Two blends used to change it by up to 8.3 % per 4 um (120 um, 4.76
/// mm): a deep basin's strips entering a shallow basin's elastic approach point with their
/// whole depth as the deep basin faded, and a barely linked small basin's large amplitude
/// moving the tread's (4.32 mm, 7 % over 12 um in the contact tool).
#[test]
fn kik_piotrowski_zones_have_no_steep_blend_from_tread_to_flange_root() {
    let (g, w) = geometry_with_law(NORMAL_LAW_KIK_PIOTROWSKI);
    let side = Side::Left;
    let sg = side.sigma();
    let rail = RailPose {
        y: 0.0,
        z: 0.0,
        roll: 0.0,
    };
    for depth in [0.05e-3, 0.12e-3, 0.3e-3] {
        let (worst, at) = largest_jump_at(&g, &w, side, &rail, 0.0, sg * 4e-6, 1575, depth);
        println!(
            "{depth} m below touching: largest change {:.2} % per 4 um at {:.3} mm",
            worst * 100.0,
            at * 1e3
        );
        assert!(
            worst < 0.03,
            "{:.2} % per 4 um at {:.3} mm, {depth} m below touching",
            worst * 100.0,
            at * 1e3
        );
    }
}

/// The wheelset at lateral shift `y` with 1 mrad of yaw, 0.1 mm below touching the
/// undeformed rail with the wheel on `side`.
fn pose_below_touching(
    g: &WheelRailGeometry,
    w: &WheelProfile,
    side: Side,
    y: f64,
) -> WheelsetPose {
    let ws0 = WheelsetPose {
        y,
        z: 0.0,
        roll: 0.0,
        yaw: 1e-3,
    };
    let (_, dz) = g
        .rigid_contact(side, w, &ws0, &RailPose::default())
        .unwrap();
    WheelsetPose {
        z: dz - 0.1e-3,
        ..ws0
    }
}

/// The search between full searches (`solver.search_interval`): at the pose of the full
/// search it gives the full search's contacts bit for bit (the same gap at the same points),
/// and at poses moved from it (10 um and 20 um laterally, 5 um down, 0.1 mrad of yaw; a
/// wheelset moving laterally at 0.05 m/s moves 10 um in a 2e-4 s step) its normal force
/// stays within 0.5 % of a full search's there (measured at most 0.19 %: 4.8 mm, 20 um), from the
/// centred tread (one zone, two basins) over the tread/flange-root transition (4.6-5.1 mm)
/// to the flank (6.75 mm). Cases where a new minimum appears between searches wait for the
/// next full search; that the coupled simulation keeps its accuracy is the accuracy table's
/// job (`docs/solver.md`).
#[test]
fn search_between_full_searches_reproduces_the_full_search() {
    let (g, w) = default_geometry();
    let rail = RailPose::default();
    let normal = |set: &ContactSet| {
        set.as_slice()
            .iter()
            .map(|c| c.semi_hertz.normal)
            .sum::<f64>()
    };
    for side in Side::BOTH {
        let sg = side.sigma();
        for y in [0.0, 3e-3, 4.6e-3, 4.8e-3, 5.0e-3, 5.1e-3, 6.75e-3] {
            let ws = pose_below_touching(&g, &w, side, sg * y);
            let mut memo = SearchMemo::default();
            let (mut full, mut tracked) = (ContactSet::default(), ContactSet::default());
            g.search(side, &w, &ws, &rail, &mut full);
            g.search_tracked(side, &w, &ws, &rail, &mut tracked, &mut memo, true);
            assert_eq!(full.as_slice(), tracked.as_slice(), "full search at {y}");
            g.search_tracked(side, &w, &ws, &rail, &mut tracked, &mut memo, false);
            assert_eq!(full.as_slice(), tracked.as_slice(), "same pose at {y}");
            for (dy, dz, dyaw) in [
                (10e-6, 0.0, 0.0),
                (20e-6, 0.0, 0.0),
                (-20e-6, -5e-6, 0.0),
                (0.0, 0.0, 1e-4),
            ] {
                let moved = WheelsetPose {
                    y: ws.y + sg * dy,
                    z: ws.z + dz,
                    yaw: ws.yaw + dyaw,
                    ..ws
                };
                g.search(side, &w, &moved, &rail, &mut full);
                g.search_tracked(side, &w, &moved, &rail, &mut tracked, &mut memo, false);
                let (nf, nt) = (normal(&full), normal(&tracked));
                println!("{side:?} y {:.2} mm moved by ({dy}, {dz}, {dyaw}): full {nf:.1} N, tracked {nt:.1} N", y * 1e3);
                assert!(
                    (nt - nf).abs() < 0.005 * nf,
                    "{side:?} y {y} moved ({dy}, {dz}, {dyaw}): {nt} against {nf}"
                );
            }
        }
    }
}

/// The search between full searches scans in full when a new minimum may penetrate: a
/// wheelset moving laterally in 5 um steps (0.025 m/s at 2e-4 s) from the tread over the
/// tread/flange-root transition (4.0-5.6 mm, 100 um below touching), each step's search
/// tracked from the last (`full = false`). Wherever the flange root starts to touch, the
/// tracked search must find the same contacts as a full search (those that carry 1 % of the
/// load or more; the normal force within 0.5 %), and most steps must still be tracked (the motion bound allows that while
/// the gap outside the zones stays above twice the motion since the last full search).
/// Without the bound (tracking until the next scheduled full search) the new flange-root
/// zone is missed.
#[test]
fn search_between_full_searches_scans_when_a_minimum_may_appear() {
    let (g, w) = default_geometry();
    let rail = RailPose::default();
    for side in Side::BOTH {
        let sg = side.sigma();
        let mut memo = SearchMemo::default();
        let (mut full, mut tracked) = (ContactSet::default(), ContactSet::default());
        let (mut steps, mut scans, mut worst) = (0, 0, 0.0f64);
        for k in 0..=320 {
            let ws = pose_below_touching(&g, &w, side, sg * (4.0e-3 + k as f64 * 5e-6));
            g.search(side, &w, &ws, &rail, &mut full);
            let scanned = g.search_tracked(side, &w, &ws, &rail, &mut tracked, &mut memo, k == 0);
            steps += 1;
            scans += usize::from(scanned);
            let (f, t) = (full.as_slice(), tracked.as_slice());
            let loads = |set: &[locotrackwear::contact::ContactPoint]| {
                set.iter().map(|c| c.semi_hertz.normal).collect::<Vec<_>>()
            };
            // contacts appear and vanish with zero load: count those with 1 % of the load
            let total: f64 = f.iter().map(|c| c.semi_hertz.normal).sum();
            let carrying = |set: &[locotrackwear::contact::ContactPoint]| {
                set.iter()
                    .filter(|c| c.semi_hertz.normal > 0.01 * total)
                    .count()
            };
            assert_eq!(
                carrying(f),
                carrying(t),
                "{side:?} at {:.3} mm: contacts {:?} N, tracked {:?} N",
                ws.y * 1e3,
                loads(f),
                loads(t)
            );
            let nf: f64 = f.iter().map(|c| c.semi_hertz.normal).sum();
            let nt: f64 = t.iter().map(|c| c.semi_hertz.normal).sum();
            worst = worst.max((nt - nf).abs() / nf);
            assert!(
                (nt - nf).abs() < 0.005 * nf,
                "{side:?} at {:.3} mm: {nt} N tracked against {nf} N",
                ws.y * 1e3
            );
        }
        println!(
            "{side:?}: {scans} of {steps} searches scanned in full, largest difference {:.3} %",
            worst * 100.0
        );
        assert!(
            2 * scans < steps,
            "{side:?}: {scans} of {steps} scanned in full"
        );
    }
}

/// A shallow zone next to a deep one across a col that is barely open: the pose of the
/// leading left wheel at 59.0707 s of the full default case (flexible track, fixed
/// profiles, implicit coupling at 1e-4 s), dumped from the simulation. The flange-root zone is
/// about 119 um deep; a separate tread minimum 0.03 um deep lies next to it across a col the
/// scan sees 0.002 um clear. A zone's strips end at the col to its neighbour, so the shallow
/// zone carries almost nothing (1 N): the wheel's normal force at this pose is within 1 % of
/// that with the wheelset 0.1 um higher or lower, where the shallow zone is gone or has
/// merged into the deep one (measured 0.12 % and 0.45 %: the deep zone's load changes by
/// 0.13 % per 0.1 um, and by 0.3 % as the two zones merge and share one set of strips).
/// Before the bound, the shallow zone's edge walk crossed the col between two scan samples and
/// took the deep zone's strips: 180 kN against 90 kN.
#[test]
fn a_shallow_zone_next_to_a_deep_one_does_not_take_its_load() {
    let (g, w) = default_geometry();
    let ws = WheelsetPose {
        y: 8.03867239627775e-3,
        z: -2.815067930378153e-3,
        roll: -1.8866585730247449e-3,
        yaw: 1.7257469260852415e-3,
    };
    let rail = RailPose {
        y: 1.0849893916236699e-3,
        z: -4.7221312778330336e-3,
        roll: 1.4502355617975915e-3,
    };
    let normal = |dz: f64| {
        let mut set = ContactSet::default();
        let moved = WheelsetPose { z: ws.z + dz, ..ws };
        g.search(Side::Left, &w, &moved, &rail, &mut set);
        let n: f64 = set.as_slice().iter().map(|c| c.semi_hertz.normal).sum();
        println!("dz {dz:e}: {} contacts, {n:.1} N", set.as_slice().len());
        n
    };
    let n0 = normal(0.0);
    for dz in [-1e-7, 1e-7] {
        let n = normal(dz);
        assert!(
            (n0 - n).abs() < 0.01 * n,
            "{n0:.1} N at the pose, {n:.1} N {dz:e} m from it"
        );
    }
}

/// Between full searches each zone edge is followed from the last search's (a Newton step with
/// that search's slope, else secant steps) instead of walked out from the minimum in scan steps
/// and refined by the Illinois method: the same crossing within the walk's own tolerance
/// (0.1 um), so the same contacts. The wheel moves 5 um per search from the tread over the
/// flange-root transition (two-zone and merged poses); every contact's normal force is within
/// 1e-5 of the wheel's load of the walked edges' (measured 1.1e-6; an edge at another crossing
/// or a scan step off moves a zone's load by percent) and its point within 0.1 um (measured
/// 0.04 um).
#[test]
fn followed_zone_edges_give_the_contacts_of_walked_edges() {
    let (g, w) = default_geometry();
    let rail = RailPose::default();
    for side in Side::BOTH {
        let sg = side.sigma();
        let (mut memo, mut walked_memo) = (SearchMemo::default(), SearchMemo::default());
        let (mut followed, mut walked) = (ContactSet::default(), ContactSet::default());
        let (mut worst_n, mut worst_s, mut tracked) = (0.0f64, 0.0f64, 0);
        for k in 0..=320 {
            let ws = pose_below_touching(&g, &w, side, sg * (4.0e-3 + k as f64 * 5e-6));
            let full = k == 0;
            let a = g.search_tracked(side, &w, &ws, &rail, &mut followed, &mut memo, full);
            walked_memo.forget_edges();
            let b = g.search_tracked(side, &w, &ws, &rail, &mut walked, &mut walked_memo, full);
            assert_eq!(a, b, "the same full searches");
            tracked += usize::from(!a);
            let (f, t) = (followed.as_slice(), walked.as_slice());
            assert_eq!(f.len(), t.len(), "{side:?} at step {k}: contact count");
            let load: f64 = t.iter().map(|c| c.semi_hertz.normal).sum();
            for (x, y) in f.iter().zip(t) {
                let (nx, ny) = (x.semi_hertz.normal, y.semi_hertz.normal);
                worst_n = worst_n.max((nx - ny).abs() / load);
                worst_s = worst_s.max((x.s_wheel - y.s_wheel).abs());
            }
        }
        println!(
            "{side:?}: {tracked} searches between full ones; largest difference of a contact's \
             normal force {worst_n:.2e} of the wheel's load, of its point {worst_s:.2e} m"
        );
        assert!(tracked > 160, "{side:?}: {tracked} tracked searches");
        assert!(worst_n < 1e-5, "{side:?}: normal force {worst_n:e}");
        assert!(worst_s < 1e-7, "{side:?}: contact point {worst_s:e} m");
    }
}
