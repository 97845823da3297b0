//! Plain-text tables with left-aligned columns.

/// Left-aligned columns; the last column is not padded.
pub(super) fn table(rows: &[Vec<String>]) -> Vec<String> {
    table_capped(rows, &[])
}

/// As [`table`], but column `i` is sized by its cells of at most `caps[i]`
/// characters; a longer cell (a file name among numbers) shifts the rest of
/// its own row only.
pub(super) fn table_capped(rows: &[Vec<String>], caps: &[usize]) -> Vec<String> {
    let n = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut w = vec![0usize; n];
    for r in rows {
        for (i, c) in r.iter().enumerate() {
            let len = c.chars().count();
            if caps.get(i).is_none_or(|cap| len <= *cap) {
                w[i] = w[i].max(len);
            }
        }
    }
    rows.iter()
        .map(|r| {
            let mut line = String::new();
            let mut target = 0usize;
            for (i, c) in r.iter().enumerate() {
                let col = line.chars().count();
                if col < target {
                    line.push_str(&" ".repeat(target - col));
                } else if i > 0 && !line.ends_with("  ") {
                    line.push_str("  ");
                }
                line.push_str(c);
                target += w[i] + 2;
            }
            line.trim_end().to_string()
        })
        .collect()
}
