//! The brief's shape rules, checked: no file in `src/` above ~1,200 lines and no function
//! above ~200 lines. A plain scanner (comments, strings, chars and lifetimes skipped; braces
//! counted) finds each `fn` and the line of its closing brace; the test fails listing every
//! offender that is not in the allow-list below.

use std::path::{Path, PathBuf};

const MAX_FILE_LINES: usize = 1200;
const MAX_FN_LINES: usize = 200;

/// Functions over the limit, known and to be split next; each entry is `path::function`.
/// A new offender fails the test; an entry no longer over the limit is reported (remove it).
const ALLOWED_LONG_FNS: &[&str] = &[];

/// Files over the limit, known and to be split next (same rule as above).
const ALLOWED_LONG_FILES: &[&str] = &[];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The source with comments, string and char literals blanked (newlines kept), so that
/// only code characters remain at their original lines.
fn code_only(src: &str) -> Vec<char> {
    let s: Vec<char> = src.chars().collect();
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    while i < s.len() {
        let c = s[i];
        let next = s.get(i + 1).copied().unwrap_or('\0');
        if c == '/' && next == '/' {
            while i < s.len() && s[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == '*' {
            let mut depth = 0;
            while i < s.len() {
                if s[i] == '/' && s.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push(' ');
                    out.push(' ');
                    i += 2;
                } else if s[i] == '*' && s.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push(' ');
                    out.push(' ');
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(s[i]));
                    i += 1;
                }
            }
        } else if (c == 'r' || (c == 'b' && next == 'r'))
            && !s.get(i.wrapping_sub(1)).is_some_and(|p| p.is_alphanumeric() || *p == '_')
            && {
                let j = if c == 'b' { i + 2 } else { i + 1 };
                let mut k = j;
                while s.get(k) == Some(&'#') {
                    k += 1;
                }
                s.get(k) == Some(&'"')
            }
        {
            // raw string r#"..."#
            let mut j = if c == 'b' { i + 2 } else { i + 1 };
            let mut hashes = 0;
            while s[j] == '#' {
                hashes += 1;
                j += 1;
            }
            j += 1;
            while j < s.len() {
                if s[j] == '"' && (0..hashes).all(|h| s.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.extend(s[i..j].iter().map(|&c| blank(c)));
            i = j;
        } else if c == '"' {
            out.push(' ');
            i += 1;
            while i < s.len() && s[i] != '"' {
                if s[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < s.len() {
                    out.push(blank(s[i]));
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{..}', '{') or a lifetime ('a).
            let close = if next == '\\' {
                (i + 2..s.len().min(i + 12)).find(|&k| s[k] == '\'')
            } else if s.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match close {
                Some(k) => {
                    out.extend(s[i..=k].iter().map(|&c| blank(c)));
                    i = k + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Each function in `src` as (name, first line, line count).
fn functions(src: &str) -> Vec<(String, usize, usize)> {
    let code = code_only(src);
    let mut line_of = Vec::with_capacity(code.len());
    let mut line = 1;
    for &c in &code {
        line_of.push(line);
        if c == '\n' {
            line += 1;
        }
    }
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut found = Vec::new();
    let mut i = 0;
    while i + 2 < code.len() {
        let is_fn = code[i] == 'f'
            && code[i + 1] == 'n'
            && code[i + 2].is_whitespace()
            && (i == 0 || !ident(code[i - 1]));
        if !is_fn {
            i += 1;
            continue;
        }
        let mut j = i + 2;
        while j < code.len() && code[j].is_whitespace() {
            j += 1;
        }
        let name_start = j;
        while j < code.len() && ident(code[j]) {
            j += 1;
        }
        let name: String = code[name_start..j].iter().collect();
        // The body opens at the first `{` outside parentheses and brackets; a `;` first
        // means a declaration without a body.
        let mut nest = 0i32;
        let mut body = None;
        while j < code.len() {
            match code[j] {
                '(' | '[' => nest += 1,
                ')' | ']' => nest -= 1,
                ';' if nest == 0 => break,
                '{' if nest == 0 => {
                    body = Some(j);
                    break;
                }
                _ => {}
            }
            j += 1;
        }
        if let (Some(open), false) = (body, name.is_empty()) {
            let mut depth = 0;
            let mut k = open;
            while k < code.len() {
                match code[k] {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
                k += 1;
            }
            let first = line_of[i];
            let last = line_of[k.min(code.len() - 1)];
            found.push((name, first, last - first + 1));
        }
        i = j.max(i + 1);
    }
    found
}

#[test]
fn scanner_measures_functions() {
    let src = "fn a() {\n    let s = \"}\";\n    let c = '{';\n    // }\n    /* { */\n}\nfn b<'x>(v: [u8; 2]) -> &'x str {\n    r#\"}\"#\n}\ntrait T { fn d(&self); }\n";
    let f = functions(src);
    assert_eq!(f, vec![("a".into(), 1, 6), ("b".into(), 7, 3)], "{f:?}");
}

#[test]
fn no_long_files_or_functions_in_src() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    let mut offenders = Vec::new();
    let mut allowed_seen = Vec::new();
    for path in &files {
        let rel = path.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/");
        let src = std::fs::read_to_string(path).unwrap();
        let lines = src.lines().count();
        if lines > MAX_FILE_LINES {
            if ALLOWED_LONG_FILES.contains(&rel.as_str()) {
                allowed_seen.push(rel.clone());
            } else {
                offenders.push(format!("{rel}: {lines} lines (file limit {MAX_FILE_LINES})"));
            }
        }
        for (name, line, n) in functions(&src) {
            if n > MAX_FN_LINES {
                let key = format!("{rel}::{name}");
                if ALLOWED_LONG_FNS.contains(&key.as_str()) {
                    allowed_seen.push(key);
                } else {
                    offenders.push(format!(
                        "{rel}:{line}: fn {name} is {n} lines (function limit {MAX_FN_LINES})"
                    ));
                }
            }
        }
    }
    let stale: Vec<_> = ALLOWED_LONG_FNS
        .iter()
        .chain(ALLOWED_LONG_FILES)
        .filter(|a| !allowed_seen.iter().any(|s| s == *a))
        .collect();
    // A stale entry is not an error (the other branch may land first), only a reminder.
    if !stale.is_empty() {
        eprintln!("allow-list entries no longer over the limit (remove them): {stale:?}");
    }
    assert!(
        offenders.is_empty(),
        "code shape (BRIEF: files under ~{MAX_FILE_LINES} lines, functions under ~{MAX_FN_LINES}):\n{}",
        offenders.join("\n")
    );
}
