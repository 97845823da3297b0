//! The transform plan, built in memory: no files are read or written.

use super::plan::*;

#[test]
fn error_lines_classified() {
    assert_eq!(
        classify("field 'parameters.a.b' is missing (Spring rate, unit N/m)"),
        Problem::Missing("a.b".into(), "Spring rate, unit N/m".into())
    );
    assert_eq!(
        split_missing("Spring rate, unit N/m"),
        (Some("N/m".into()), "Spring rate".into())
    );
    assert_eq!(
        classify("field 'parameters.x' is not a parameter of this model (modules: a=b)"),
        Problem::Unused("x".into())
    );
    assert!(matches!(
        classify("field 'parameters.x': value null is not a number"),
        Problem::Value(n, _) if n == "x"
    ));
    assert!(matches!(
        classify("field 'modules.s' is missing; allowed: a, b"),
        Problem::SlotMissing(s, _) if s == "s"
    ));
    assert!(matches!(
        classify("inconsistent machine"),
        Problem::Other(_)
    ));
}
