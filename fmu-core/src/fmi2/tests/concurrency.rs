//! Concurrency and scale: threads and many instances.

use super::kit::*;
use crate::fmi2::*;

fn lag_run(fmu: &Fmu, k: usize) -> Vec<u64> {
    let h = lag(fmu);
    h.init_lag(0.01 + 0.01 * k as f64, k as f64 - 3.5);
    h.run(2000, 0.001)
}

#[test]
fn eight_threads_match_serial_results() {
    let fmu = Fmu::new("threads");
    let serial: Vec<Vec<u64>> = (0..8).map(|k| lag_run(&fmu, k)).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..8)
            .map(|k| {
                let fmu = &fmu;
                s.spawn(move || lag_run(fmu, k))
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(serial, parallel);
}

#[test]
fn thousand_instances_alive_at_once() {
    let fmu = Fmu::new("thousand");
    let hs: Vec<H> = (0..1000).map(|_| lag(&fmu)).collect();
    for (i, h) in hs.iter().enumerate() {
        h.init();
        h.sr(U, i as f64);
    }
    for h in &hs {
        assert_eq!(h.step(0.1), Fmi2Status::Ok);
    }
    for (i, h) in hs.iter().enumerate() {
        let want = i as f64 * (1.0 - (-1.0f64).exp());
        assert!(
            (h.real(Y) - want).abs() <= 1e-12 * want.max(1.0),
            "instance {i}"
        );
    }
}
