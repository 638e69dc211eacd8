//! The file-level import graph of one crate and its circles (`layering`).
//!
//! Files are found from the crate's root file (`lib.rs` or `main.rs`) down its `mod name;`
//! declarations. An edge A → B means that code in A names, by a `use` or by a path (`crate::…`,
//! `super::…`, `self::…`, or `child::…` for a child module in scope), an item whose home file is
//! B. A name re-exported by a module's root file (`mod.rs`, `lib.rs`, or `foo.rs` beside
//! `foo/`) is followed to the file that defines it, also through `pub use child::*`.
//!
//! Not edges, so not circles:
//! * a root file's re-exports (the root is the module's public face, not a user of its files);
//! * a file naming an item of a root file above it (a module's root holds what its files share,
//!   and it may in turn call them);
//! * code under `#[cfg(test)]` or `#[cfg(doc)]`: nothing imports a test module, and doc-only
//!   imports and comments compile to nothing.
//!
//! The reader is a tokenizer, not a Rust parser: comments, string and character literals are
//! removed first; macros other than `use` inside them are not looked into.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The graph of one crate.
pub struct CrateGraph {
    files: Vec<SourceFile>,
    /// (from, to, lines in `from` that name `to`), from ≠ to.
    edges: Vec<(usize, usize, Vec<usize>)>,
}

struct SourceFile {
    /// Path relative to the directory of the crate's root file.
    rel: PathBuf,
    /// Module path (`["sim", "track"]`; empty for the crate root).
    module: Vec<String>,
    /// Declares child modules in files (`mod name;`).
    root: bool,
    code: Vec<Token>,
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    /// `::`
    PathSep,
    Punct(char),
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    line: usize,
}

/// One path named in a file.
struct Mention {
    /// The module the path is written in (the file's, or an inline module's inside it).
    scope: Vec<String>,
    /// As written, e.g. `["super", "track", "NominalTrack"]`.
    path: Vec<String>,
    /// The name a `use` binds (alias, or `*` for a glob); the last segment otherwise.
    name: String,
    line: usize,
    /// Part of a `pub use` / `pub(…) use`.
    reexport: bool,
    /// Written as `child::…` without `self::`: counts only if `child` is a module in scope.
    child: bool,
}

/// `text` with comments, string and character literals removed (newlines kept).
fn strip_comments_and_literals(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let (c, next) = (b[i], b.get(i + 1).copied());
        let raw_start = c == 'r'
            && matches!(next, Some('"' | '#'))
            && (i == 0 || !is_ident(b[i - 1]) || (b[i - 1] == 'b' && (i < 2 || !is_ident(b[i - 2]))));
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if b[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
        } else if raw_start {
            let hashes = b[i + 1..].iter().take_while(|&&h| h == '#').count();
            let mut j = i + 1 + hashes;
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            while j < b.len() && !(b[j] == '"' && (1..=hashes).all(|h| b.get(j + h) == Some(&'#'))) {
                if b[j] == '\n' {
                    out.push('\n');
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j + 1 + hashes;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                }
                if b.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            out.push_str("\"\"");
            i += 1;
        } else if c == '\'' && next == Some('\\') {
            i += 2;
            while i < b.len() && b[i] != '\'' {
                i += 1;
            }
            out.push_str("' '");
            i += 1;
        } else if c == '\'' && b.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Identifiers, `::` and single punctuation characters; numbers and whitespace dropped.
fn tokens(code: &str) -> Vec<Token> {
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let c: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < c.len() {
            let line = n + 1;
            if c[i].is_alphabetic() || c[i] == '_' {
                let s: String = c[i..].iter().take_while(|x| x.is_alphanumeric() || **x == '_').collect();
                i += s.chars().count();
                out.push(Token { tok: Tok::Ident(s), line });
            } else if c[i] == ':' && c.get(i + 1) == Some(&':') {
                out.push(Token { tok: Tok::PathSep, line });
                i += 2;
            } else if c[i].is_ascii_digit() {
                let digit_after = |k: usize| c.get(k + 1).is_some_and(|x| x.is_ascii_digit());
                while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_' || (c[i] == '.' && digit_after(i))) {
                    i += 1;
                }
            } else {
                if !c[i].is_whitespace() {
                    out.push(Token { tok: Tok::Punct(c[i]), line });
                }
                i += 1;
            }
        }
    }
    out
}

fn tok(t: &[Token], k: usize) -> Option<&Tok> {
    t.get(k).map(|t| &t.tok)
}

fn ident(t: &[Token], k: usize) -> Option<&str> {
    match tok(t, k) {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// At `#[cfg(test)]` or `#[cfg(doc)]`: the index just past the item it gates (up to its `;`
/// or its closing brace); else `None`.
fn skip_gated_item(t: &[Token], i: usize) -> Option<usize> {
    let gated = tok(t, i) == Some(&Tok::Punct('#'))
        && tok(t, i + 1) == Some(&Tok::Punct('['))
        && ident(t, i + 2) == Some("cfg")
        && tok(t, i + 3) == Some(&Tok::Punct('('))
        && matches!(ident(t, i + 4), Some("test" | "doc"))
        && tok(t, i + 5) == Some(&Tok::Punct(')'))
        && tok(t, i + 6) == Some(&Tok::Punct(']'));
    if !gated {
        return None;
    }
    let (mut k, mut nest, mut braces) = (i + 7, 0usize, 0usize);
    while let Some(x) = tok(t, k) {
        k += 1;
        match x {
            Tok::Punct('(' | '[') => nest += 1,
            Tok::Punct(')' | ']') => nest = nest.saturating_sub(1),
            Tok::Punct(';') if nest == 0 && braces == 0 => return Some(k),
            Tok::Punct('{') if nest == 0 => braces += 1,
            Tok::Punct('}') if nest == 0 => {
                braces -= 1;
                if braces == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    Some(k)
}

/// One `use` tree from `t[*i]` expanded into (path, bound name) pairs under `prefix`.
fn use_tree(t: &[Token], i: &mut usize, prefix: &[String], out: &mut Vec<(Vec<String>, String)>) {
    let mut path = prefix.to_vec();
    loop {
        match tok(t, *i) {
            // `{self, …}`: the prefix itself.
            Some(Tok::Ident(s)) if s == "self" && !prefix.is_empty() && path.len() == prefix.len() => *i += 1,
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                *i += 1;
            }
            Some(Tok::Punct('*')) => {
                *i += 1;
                out.push((path, "*".into()));
                return;
            }
            Some(Tok::Punct('{')) => {
                *i += 1;
                loop {
                    match tok(t, *i) {
                        Some(Tok::Punct('}')) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(',')) => *i += 1,
                        None => return,
                        _ => use_tree(t, i, &path, out),
                    }
                }
            }
            _ => return,
        }
        match tok(t, *i) {
            Some(Tok::PathSep) => *i += 1,
            Some(Tok::Ident(s)) if s == "as" => {
                let alias = ident(t, *i + 1).unwrap_or("_").to_string();
                *i += 2;
                out.push((path, alias));
                return;
            }
            _ => {
                let name = path.last().cloned().unwrap_or_default();
                out.push((path, name));
                return;
            }
        }
    }
}

/// The rest of a path after `t[*i]` (`::ident` repeated), appended to `path`.
fn path_tail(t: &[Token], i: &mut usize, path: &mut Vec<String>) {
    while tok(t, *i) == Some(&Tok::PathSep) {
        match ident(t, *i + 1) {
            Some(s) => path.push(s.to_string()),
            None => break,
        }
        *i += 2;
    }
}

/// The paths a file names and the names it defines at file level.
fn mentions(f: &SourceFile) -> (Vec<Mention>, Vec<String>) {
    let t = &f.code;
    let (mut out, mut defined) = (Vec::new(), Vec::new());
    let mut scope = f.module.clone();
    // Brace depth, and the depths at which inline modules opened.
    let (mut depth, mut inline) = (0usize, Vec::<usize>::new());
    let mut i = 0;
    while i < t.len() {
        if let Some(next) = skip_gated_item(t, i) {
            i = next;
            continue;
        }
        let line = t[i].line;
        let starts_path =
            tok(t, i + 1) == Some(&Tok::PathSep) && !(i >= 1 && matches!(t[i - 1].tok, Tok::PathSep | Tok::Punct('$')));
        match &t[i].tok {
            Tok::Punct('{') => {
                depth += 1;
                i += 1;
            }
            Tok::Punct('}') => {
                if inline.last() == Some(&depth) {
                    inline.pop();
                    scope.pop();
                }
                depth = depth.saturating_sub(1);
                i += 1;
            }
            Tok::Ident(k) if k == "mod" => {
                if let Some(name) = ident(t, i + 1) {
                    if inline.is_empty() {
                        defined.push(name.to_string());
                    }
                    if tok(t, i + 2) == Some(&Tok::Punct('{')) {
                        depth += 1;
                        inline.push(depth);
                        scope.push(name.to_string());
                        i += 2;
                    }
                }
                i += 1;
            }
            Tok::Ident(k)
                if inline.is_empty()
                    && matches!(
                        k.as_str(),
                        "fn" | "struct" | "enum" | "const" | "static" | "type" | "trait" | "union"
                    ) =>
            {
                if let Some(name) = ident(t, i + 1) {
                    defined.push(name.to_string());
                }
                i += 1;
            }
            Tok::Ident(k) if k == "use" => {
                let reexport = i >= 1 && (ident(t, i - 1) == Some("pub") || t[i - 1].tok == Tok::Punct(')'));
                i += 1;
                if tok(t, i) == Some(&Tok::PathSep) {
                    i += 1;
                }
                let mut paths = Vec::new();
                use_tree(t, &mut i, &[], &mut paths);
                for (path, name) in paths {
                    out.push(Mention { scope: scope.clone(), path, name, line, reexport, child: false });
                }
            }
            Tok::Ident(k) if starts_path => {
                let child = !matches!(k.as_str(), "crate" | "super" | "self");
                let mut path = if child { vec!["self".to_string(), k.clone()] } else { vec![k.clone()] };
                i += 1;
                path_tail(t, &mut i, &mut path);
                let name = path.last().cloned().unwrap_or_default();
                out.push(Mention { scope: scope.clone(), path, name, line, reexport: false, child });
            }
            _ => i += 1,
        }
    }
    (out, defined)
}

/// A path written in `scope` made absolute (from the crate root); `None` when it names another
/// crate. `is_module` tells the crate's modules apart.
fn absolute(scope: &[String], path: &[String], is_module: &dyn Fn(&[String]) -> bool) -> Option<Vec<String>> {
    let (first, mut rest) = path.split_first()?;
    let mut abs = match first.as_str() {
        "crate" => Vec::new(),
        "self" => scope.to_vec(),
        "super" => {
            let mut abs = scope.to_vec();
            abs.pop()?;
            while let Some(("super", tail)) = rest.split_first().map(|(s, t)| (s.as_str(), t)) {
                abs.pop()?;
                rest = tail;
            }
            abs
        }
        // A bare first segment in a `use`: a module in scope, else another crate.
        _ => {
            let mut abs = scope.to_vec();
            abs.push(first.clone());
            if !is_module(&abs) {
                return None;
            }
            abs
        }
    };
    abs.extend(rest.iter().cloned());
    Some(abs)
}

/// Files of the crate rooted at `root`, each with its module path and tokens.
fn read_files(root: &Path) -> Vec<SourceFile> {
    let base = root.parent().expect("a root file has a directory").to_path_buf();
    let mut files = Vec::new();
    let mut queue = vec![(root.to_path_buf(), Vec::<String>::new())];
    while let Some((path, module)) = queue.pop() {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let code = tokens(&strip_comments_and_literals(&text));
        let dir = match path.file_stem().and_then(|s| s.to_str()) {
            Some("mod") => path.parent().expect("in a directory").to_path_buf(),
            _ if module.is_empty() => base.clone(),
            _ => path.with_extension(""),
        };
        let (mut k, mut depth, mut root) = (0, 0usize, false);
        while k < code.len() {
            if let Some(next) = skip_gated_item(&code, k) {
                k = next;
                continue;
            }
            match &code[k].tok {
                Tok::Punct('{') => depth += 1,
                Tok::Punct('}') => depth = depth.saturating_sub(1),
                Tok::Ident(m) if m == "mod" && depth == 0 && tok(&code, k + 2) == Some(&Tok::Punct(';')) => {
                    if let Some(name) = ident(&code, k + 1) {
                        let flat = dir.join(format!("{name}.rs"));
                        let file = if flat.exists() { flat } else { dir.join(name).join("mod.rs") };
                        let mut m = module.clone();
                        m.push(name.to_string());
                        queue.push((file, m));
                        root = true;
                    }
                }
                _ => {}
            }
            k += 1;
        }
        let rel = path.strip_prefix(&base).unwrap_or(&path).to_path_buf();
        files.push(SourceFile { rel, module, root, code });
    }
    files.sort_by(|a, b| a.rel.cmp(&b.rel));
    files
}

impl CrateGraph {
    /// Reads the crate whose root file is `root` (e.g. `src/lib.rs`).
    pub fn read(root: &Path) -> CrateGraph {
        let files = read_files(root);
        let index: HashMap<Vec<String>, usize> = files.iter().enumerate().map(|(i, f)| (f.module.clone(), i)).collect();
        let is_module = |m: &[String]| index.contains_key(m);
        let parsed: Vec<(Vec<Mention>, Vec<String>)> = files.iter().map(mentions).collect();
        // File-level re-exports of each file: bound name → absolute path (`*` for globs).
        let reexports: Vec<Vec<(String, Vec<String>)>> = parsed
            .iter()
            .zip(&files)
            .map(|((ms, _), f)| {
                ms.iter()
                    .filter(|m| m.reexport && m.scope == f.module)
                    .filter_map(|m| Some((m.name.clone(), absolute(&m.scope, &m.path, &is_module)?)))
                    .collect()
            })
            .collect();
        // The home file of an absolute path: the longest module prefix, then through
        // re-exports (named, else a glob whose source defines the name).
        let home = |abs: &[String]| -> Option<usize> {
            let mut abs = abs.to_vec();
            for _ in 0..16 {
                let k = (0..=abs.len()).rev().find(|&k| index.contains_key(&abs[..k]))?;
                let f = index[&abs[..k]];
                let Some(name) = abs.get(k).filter(|n| *n != "*") else { return Some(f) };
                let named = reexports[f].iter().find(|(n, _)| n == name).map(|(_, p)| p.clone());
                let globbed = || {
                    reexports[f]
                        .iter()
                        .filter(|(n, _)| n == "*")
                        .find(|(_, src)| index.get(src).is_some_and(|&g| parsed[g].1.contains(name)))
                        .map(|(_, src)| src.clone())
                };
                let next = match named.or_else(|| if parsed[f].1.contains(name) { None } else { globbed() }) {
                    Some(p) => p,
                    None => return Some(f),
                };
                abs = next.into_iter().chain(abs[k + 1..].iter().cloned()).collect();
            }
            None
        };
        let mut edges: Vec<(usize, usize, Vec<usize>)> = Vec::new();
        for (from, (ms, _)) in parsed.iter().enumerate() {
            for m in ms {
                if m.reexport && files[from].root && m.scope == files[from].module {
                    continue;
                }
                let Some(abs) = absolute(&m.scope, &m.path, &is_module) else { continue };
                if m.child && !is_module(&abs[..m.scope.len() + 1]) {
                    continue;
                }
                let Some(to) = home(&abs) else { continue };
                let above = files[to].root && files[from].module.starts_with(&files[to].module);
                if to == from || above {
                    continue;
                }
                match edges.iter_mut().find(|e| e.0 == from && e.1 == to) {
                    Some(e) if !e.2.contains(&m.line) => e.2.push(m.line),
                    Some(_) => {}
                    None => edges.push((from, to, vec![m.line])),
                }
            }
        }
        CrateGraph { files, edges }
    }

    /// Number of files and of edges.
    pub fn size(&self) -> (usize, usize) {
        (self.files.len(), self.edges.len())
    }

    /// Every import circle: the files of each strongly connected component of more than one
    /// file, with the edges inside it as `from:lines → to`.
    pub fn cycles(&self) -> Vec<String> {
        let mut report: Vec<String> = strongly_connected(self.files.len(), &self.edges)
            .into_iter()
            .filter(|c| c.len() > 1)
            .map(|mut comp| {
                comp.sort_unstable();
                let name = |f: usize| self.files[f].rel.display().to_string();
                let files: Vec<String> = comp.iter().map(|&f| name(f)).collect();
                let inner: Vec<String> = self
                    .edges
                    .iter()
                    .filter(|e| comp.contains(&e.0) && comp.contains(&e.1))
                    .map(|(a, b, lines)| {
                        let lines: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
                        format!("{}:{} → {}", name(*a), lines.join(","), name(*b))
                    })
                    .collect();
                format!("{} ({})", files.join(" ↔ "), inner.join("; "))
            })
            .collect();
        report.sort();
        report
    }
}

/// Tarjan's strongly connected components of the graph on `0..n` (recursive; the graphs are
/// a few hundred files).
fn strongly_connected(n: usize, edges: &[(usize, usize, Vec<usize>)]) -> Vec<Vec<usize>> {
    struct State {
        adj: Vec<Vec<usize>>,
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(v: usize, s: &mut State) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on_stack[v] = true;
        for w in s.adj[v].clone() {
            match s.index[w] {
                None => {
                    visit(w, s);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on_stack[w] => s.low[v] = s.low[v].min(iw),
                Some(_) => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack[w] = false;
                comp.push(w);
                if w == v {
                    break;
                }
            }
            s.out.push(comp);
        }
    }
    let mut adj = vec![Vec::new(); n];
    for (a, b, _) in edges {
        adj[*a].push(*b);
    }
    let mut s = State {
        adj,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(v, &mut s);
        }
    }
    s.out
}
