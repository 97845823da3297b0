//! A study file's unknown variables are named with the close names of the
//! right kind ("did you mean"): a connection's start among the outputs, its
//! end among the inputs, a parameter among parameters and inputs, a record
//! among the outputs.

use std::collections::BTreeMap;
use std::fs;
use std::path::Path;

#[test]
fn unknown_study_variables_get_did_you_mean() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut registries = BTreeMap::new();
    for f in ["volume.json", "orifice.json"] {
        let p = fmu_export::prepare(&root.join("machines").join(f)).unwrap();
        registries.insert(p.desc.model_identifier.clone(), p.registry);
    }
    let dir = std::env::temp_dir().join(format!("fmu-export-study-names-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    let study = dir.join("typos.json");
    fs::write(
        &study,
        r#"{"name":"typos","components":{"line":"Volume","load":"Orifice"},
            "connections":["line.presure -> load.p_1","load.Q -> line.Q_ot_2"],
            "parameters":{"line.volume.VV":0.01},
            "record":["line.pressure","line.Q_nett"],
            "default_experiment":{"stop_time":1.0,"step_size":1e-3}}"#,
    )
    .unwrap();
    let e = fmu_export::ssp::write_ssp(&study, &registries, &dir, &dir).unwrap_err();
    for want in [
        "Volume has no variable 'presure'; did you mean pressure?",
        "Volume has no variable 'Q_ot_2'; did you mean Q_out_2",
        "Volume has no variable 'volume.VV'; did you mean volume.V?",
        "Volume has no variable 'Q_nett'; did you mean Q_net?",
    ] {
        assert!(e.contains(want), "missing {want:?} in:\n{e}");
    }
    // an input is not offered for a connection's start, nor an output for its end
    let start = e.lines().find(|l| l.contains("'presure'")).unwrap();
    assert!(!start.contains("Q_in"), "{start}");
    let end = e.lines().find(|l| l.contains("'Q_ot_2'")).unwrap();
    assert!(!end.contains("Q_net"), "{end}");
    let _ = fs::remove_dir_all(&dir);
}
