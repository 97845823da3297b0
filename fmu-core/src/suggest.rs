//! "Did you mean" suggestions for mistyped names: of parameters in
//! description files (`params::ParamReader`), of variables in study files
//! and of the packer's command-line arguments. Uses nothing of the crate.

/// `"; did you mean A, B?"` for the names close to `wanted`, or `""`.
pub fn did_you_mean(wanted: &str, names: &[String]) -> String {
    let close = close_matches(wanted, names);
    if close.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", close.join(", "))
    }
}

/// Edit distance (Levenshtein) between two strings.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// Names close to `wanted`: a small edit distance (of the whole name or
/// its last dotted part) or one containing the other; best first, at most 5.
pub fn close_matches(wanted: &str, names: &[String]) -> Vec<String> {
    let w = wanted.to_lowercase();
    let w_last = w.rsplit('.').next().unwrap_or(&w).to_string();
    let limit = |s: &str| (s.chars().count() / 3).max(2);
    let mut scored: Vec<(usize, &String)> = names
        .iter()
        .filter_map(|n| {
            let l = n.to_lowercase();
            let last = l.rsplit('.').next().unwrap_or(&l);
            let d_full = edit_distance(&w, &l);
            let d_last = edit_distance(&w_last, last);
            if d_full <= limit(&w) {
                Some((d_full, n))
            } else if d_last <= limit(&w_last).min(2) {
                Some((d_last + 1, n))
            } else if w.len() >= 3 && (l.contains(&w) || (w.contains(&l) && l.len() >= 3)) {
                Some((limit(&w) + 1, n))
            } else {
                None
            }
        })
        .collect();
    scored.sort();
    scored.into_iter().take(5).map(|(_, n)| n.clone()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions() {
        let names: Vec<String> = ["setting_piston.lchain", "setting_piston.Lact", "swivel.J"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(
            close_matches("setting_piston.lchian", &names)[0],
            "setting_piston.lchain"
        );
        assert_eq!(close_matches("lchain", &names)[0], "setting_piston.lchain");
        assert!(close_matches("zzzzzzzz", &names).is_empty());
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
