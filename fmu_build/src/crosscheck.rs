//! `fmu_build crosscheck [--fmu PATH] [--stop-time T] [--interval S] [--out DIR]`: an
//! fmi-cross-check style result set of the packaged FMU, so that tool vendors can verify it in
//! their tools (issue 14).
//!
//! Runs the FMU's `DefaultExperiment` (start 0, stop 65.754 s, communication step 1 ms) through
//! the C ABI of the packaged linux64 binary with default parameters and writes, in the
//! cross-check layout `DIR/fmus/2.0/cs/<platform>/LocoTrackWear/<version>/LocoTrackWear/`:
//! - `LocoTrackWear.fmu` (a copy of the package),
//! - `LocoTrackWear_ref.csv`: `"time"` and [`SIGNALS`] every `--interval` (default 0.1 s), quoted
//!   header, one row per output point, values with 17 significant digits;
//! - `LocoTrackWear_ref.opt`: `StartTime`, `StopTime`, `StepSize`, `RelTol`;
//! - `ReadMe.md`: what the signals are, how they were produced and how to compare them.
//!
//! The same result set holds for every platform folder of the package: the binaries are built
//! from one source with the same profile (the Windows DLL agrees to about 1e-3 relative after
//! 20 ms, from last-bit differences of the C math libraries; see `docs/fmi-interface.md`).

use crate::capi::{callbacks, check, file_uri, unpack, Fmu};
use locotrackwear::fmi2::types::*;
use locotrackwear::model_description::{default_stop_time, DEFAULT_STEP_SIZE, MODEL_IDENTIFIER};
use locotrackwear::variables;
use std::ffi::CString;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// The signals of the reference result: what an importer would plot of this model.
pub const SIGNALS: [&str; 10] = [
    "vehicle.position",
    "wheelset[1].y",
    "wheelset[1].left.P",
    "wheelset[1].left.Q",
    "wheelset[1].left.derailment_coefficient",
    "wheelset[1].right.P",
    "wheelset[1].gauge_widening",
    "carbody.floor[1].acc_y",
    "wheelset[1].left.wear_area",
    "wheelset[1].left.flange_thickness",
];

/// Options of `crosscheck`.
pub struct Opts {
    pub fmu: PathBuf,
    pub stop_time: f64,
    pub interval: f64,
    pub out: PathBuf,
}

pub fn parse(args: &[String], default_fmu: PathBuf) -> Result<Opts, String> {
    let mut o = Opts {
        fmu: default_fmu,
        stop_time: default_stop_time(),
        interval: 0.1,
        out: PathBuf::from("results/cross-check"),
    };
    let mut i = 0;
    while i < args.len() {
        let val = args
            .get(i + 1)
            .ok_or_else(|| format!("crosscheck: {} needs a value", args[i]))?;
        let num = |v: &str| {
            v.parse::<f64>()
                .map_err(|e| format!("crosscheck: {}: {e}", args[i]))
        };
        match args[i].as_str() {
            "--fmu" => o.fmu = PathBuf::from(val),
            "--stop-time" => o.stop_time = num(val)?,
            "--interval" => o.interval = num(val)?,
            "--out" => o.out = PathBuf::from(val),
            a => return Err(format!("crosscheck: unknown option {a}")),
        }
        i += 2;
    }
    let steps = o.interval / DEFAULT_STEP_SIZE;
    if !(o.stop_time > 0.0 && o.interval > 0.0 && (steps - steps.round()).abs() < 1e-9) {
        return Err(format!(
            "crosscheck: --stop-time must be > 0 and --interval a positive multiple of {DEFAULT_STEP_SIZE} s"
        ));
    }
    Ok(o)
}

/// The folder of the result set under `out`.
pub fn result_dir(out: &Path) -> PathBuf {
    out.join("fmus/2.0/cs/linux64")
        .join(MODEL_IDENTIFIER)
        .join(env!("CARGO_PKG_VERSION"))
        .join(MODEL_IDENTIFIER)
}

/// Runs the experiment and writes the result set; returns its folder.
pub fn run(o: &Opts, work: &Path) -> Result<PathBuf, String> {
    unpack(&o.fmu, work)?;
    let fmu = Fmu::load(&work.join("binaries/linux64/LocoTrackWear.so"))?;
    let vrs: Vec<u32> = SIGNALS
        .iter()
        .map(|n| {
            variables::by_name(n)
                .map(|v| v.value_reference)
                .ok_or_else(|| format!("crosscheck: {n} is not a variable"))
        })
        .collect::<Result<_, _>>()?;
    let cb = callbacks();
    let name = CString::new("crosscheck").unwrap();
    let guid = CString::new(variables::guid()).unwrap();
    let uri = CString::new(file_uri(&work.join("resources"))).unwrap();
    let per_row = (o.interval / DEFAULT_STEP_SIZE).round() as usize;
    let n_steps = (o.stop_time / DEFAULT_STEP_SIZE).round() as usize;
    let mut csv = String::from("\"time\"");
    for s in SIGNALS {
        write!(csv, ",\"{s}\"").unwrap();
    }
    csv.push('\n');
    let mut v = vec![0.0; vrs.len()];
    // SAFETY: FMI 2.0 calls with valid arguments on the loaded library.
    unsafe {
        let c = (fmu.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        if c.is_null() {
            return Err("fmi2Instantiate returned NULL".into());
        }
        let result = (|| {
            check(
                (fmu.setup)(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, o.stop_time),
                "fmi2SetupExperiment",
            )?;
            check((fmu.enter)(c), "fmi2EnterInitializationMode")?;
            check((fmu.exit)(c), "fmi2ExitInitializationMode")?;
            let mut row = |k: usize, csv: &mut String| -> Result<(), String> {
                check(
                    (fmu.get_real)(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()),
                    "fmi2GetReal",
                )?;
                write!(csv, "{}", k as f64 * DEFAULT_STEP_SIZE).unwrap();
                for x in &v {
                    write!(csv, ",{x:.17e}").unwrap();
                }
                csv.push('\n');
                Ok(())
            };
            row(0, &mut csv)?;
            for k in 0..n_steps {
                let t = k as f64 * DEFAULT_STEP_SIZE;
                check(
                    (fmu.do_step)(c, t, DEFAULT_STEP_SIZE, FMI2_TRUE),
                    "fmi2DoStep",
                )?;
                if (k + 1) % per_row == 0 || k + 1 == n_steps {
                    row(k + 1, &mut csv)?;
                }
            }
            check((fmu.terminate)(c), "fmi2Terminate")
        })();
        (fmu.free)(c);
        result?;
    }
    let dir = result_dir(&o.out);
    fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let w = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        fs::write(&p, bytes).map_err(|e| format!("{}: {e}", p.display()))
    };
    w(
        &format!("{MODEL_IDENTIFIER}.fmu"),
        &fs::read(&o.fmu).map_err(|e| e.to_string())?,
    )?;
    w(&format!("{MODEL_IDENTIFIER}_ref.csv"), csv.as_bytes())?;
    let opt = format!(
        "StartTime, 0.0\nStopTime, {}\nStepSize, {DEFAULT_STEP_SIZE}\nRelTol, 0.0001\n",
        o.stop_time
    );
    w(&format!("{MODEL_IDENTIFIER}_ref.opt"), opt.as_bytes())?;
    let mut readme = format!(
        "# {MODEL_IDENTIFIER} {}: reference result\n\n\
         Co-simulation of the FMU's DefaultExperiment with default parameters: start 0 s, stop \
         {} s, communication step {DEFAULT_STEP_SIZE} s (the FMU's internal step is \
         `solver.step`, 1e-4 s), no inputs (the `traction.torque[i]` inputs stay 0). Produced \
         by `fmu_build crosscheck` (`make cross-check`) through the FMI 2.0 C ABI of the \
         packaged linux64 binary; output every {} s.\n\n\
         The FMU is deterministic: the same binary gives the same result bit for bit. The \
         win64 and darwin64 binaries are built from the same source; their C math libraries \
         differ in the last bit for some arguments, so compare with a relative tolerance \
         (RelTol 1e-4 on signals that are not near zero).\n\n| signal | unit | description |\n| --- | --- | --- |\n",
        env!("CARGO_PKG_VERSION"),
        o.stop_time,
        o.interval
    );
    for n in SIGNALS {
        let v = variables::by_name(n).expect("checked above");
        writeln!(
            readme,
            "| `{n}` | {} | {} |",
            v.unit.unwrap_or("-"),
            v.description
        )
        .unwrap();
    }
    w("ReadMe.md", readme.as_bytes())?;
    Ok(dir)
}
