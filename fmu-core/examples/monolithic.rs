//! Monolithic reference of a system study, all states in one solver:
//! `cargo run --release -p fmu-core --example monolithic -- STUDY OUT.csv [DT] [RTOL]`
//! (STUDY: mmc_load_steps, c24_over_centre or regeneration)
//! writes the study's recorded variables every DT seconds (default 1e-4) at
//! relative tolerance RTOL (default 1e-8). Used by scripts/study_errors.py.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use axial_piston_fmu::reference::{
    c24_over_centre, mmc_load_steps, regeneration, C24_RECORD, MMC_RECORD, REGEN_RECORD,
};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 || args[0] == "--help" || args[0] == "-h" {
        eprintln!("usage: monolithic <study> <out.csv> [dt] [rtol]\nstudies with a monolithic reference: mmc_load_steps, c24_over_centre, regeneration");
        return ExitCode::from(2);
    }
    let num = |i: usize, d: f64| -> Result<f64, String> {
        args.get(i)
            .map(|s| {
                s.parse::<f64>()
                    .map_err(|_| format!("'{s}' is not a number"))
            })
            .unwrap_or(Ok(d))
    };
    let (dt, rtol) = match (num(2, 1e-4), num(3, 1e-8)) {
        (Ok(a), Ok(b)) if a > 0.0 && b > 0.0 => (a, b),
        (Err(e), _) | (_, Err(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        _ => {
            eprintln!("error: dt and rtol must be > 0");
            return ExitCode::from(2);
        }
    };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let t0 = Instant::now();
    let (rows, record) = match args[0].as_str() {
        "mmc_load_steps" => (mmc_load_steps(&root, dt, None, rtol), MMC_RECORD),
        "c24_over_centre" => (c24_over_centre(&root, dt, None, rtol), C24_RECORD),
        "regeneration" => (regeneration(&root, dt, None, rtol), REGEN_RECORD),
        other => (
            Err(format!(
                "no monolithic reference for study '{other}' (available: mmc_load_steps, c24_over_centre, regeneration)"
            )),
            MMC_RECORD,
        ),
    };
    let rows = match rows {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut out = String::from("time");
    for n in record {
        out.push(',');
        out.push_str(n);
    }
    out.push('\n');
    for r in &rows {
        let line: Vec<String> = r.iter().map(|x| format!("{x:.12e}")).collect();
        out.push_str(&line.join(","));
        out.push('\n');
    }
    let write = std::fs::File::create(&args[1]).and_then(|mut f| f.write_all(out.as_bytes()));
    if let Err(e) = write {
        eprintln!("error: {}: {e}", args[1]);
        return ExitCode::FAILURE;
    }
    eprintln!(
        "{}: {} samples every {dt} s at rtol {rtol} in {:.2} s; wrote {}",
        args[0],
        rows.len(),
        t0.elapsed().as_secs_f64(),
        args[1]
    );
    ExitCode::SUCCESS
}
