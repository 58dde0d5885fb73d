//! The Scheme vocabulary's reference text: `src/lisp_bindings/help/*.md`, one entry per
//! Scheme-visible name. The same files are the Rust docs of [`super::vocabulary`] and what
//! `(help 'name)`, `(help "fragment")` and `(apropos "fragment")` print, so the two cannot
//! drift; `tests/help.rs` fails when a Scheme-visible name has no entry, when an entry's
//! signature differs from the one the function was registered with, or when an example's
//! stated value is not what it gives.
//!
//! An entry is a `## name` heading, then its signature line(s) in backticks, prose, and
//! ```` ```scheme ```` examples in which `;; => text` states the printed value of the form
//! before it and `;; error: text` a part of its error message.

use std::sync::OnceLock;

use steel::rvals::SteelVal;

use super::convert::SResult;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{add_functions, error, name, show, symbols, world, Native};
use super::designators::DesignatorValue;
use super::state::current_state;
use crate::predicates::explain::{explain_reachable, explain_stable, explain_visible};

/// The help files: (group, text), in the order `(help)` lists them.
pub const HELP_FILES: &[(&str, &str)] = &[
    ("world", include_str!("help/world.md")),
    ("types and classes", include_str!("help/knowledge.md")),
    ("physics and base", include_str!("help/base.md")),
    ("robot", include_str!("help/robot.md")),
    ("arms and motions", include_str!("help/arms.md")),
    ("containers", include_str!("help/containers.md")),
    ("render", include_str!("help/render.md")),
    ("costmap", include_str!("help/costmap.md")),
    ("designators", include_str!("help/designators.md")),
    ("minikanren", include_str!("help/minikanren.md")),
    ("relations", include_str!("help/relations.md")),
    ("plans and tests", include_str!("help/plans.md")),
    ("help", include_str!("help/help.md")),
];

/// One documented name.
#[derive(Clone, Debug)]
pub struct HelpEntry {
    /// The Scheme name.
    pub name: String,
    /// The group (file) it is documented in.
    pub group: &'static str,
    /// The signature lines, backticks removed: `(stable? world object) → #t or #f`.
    pub signatures: Vec<String>,
    /// Everything under the heading, Markdown as written.
    pub body: String,
}

impl HelpEntry {
    /// The first sentence of the prose after the signatures.
    pub fn summary(&self) -> String {
        let prose: String = self
            .body
            .lines()
            .skip_while(|l| l.trim().is_empty() || l.trim_start().starts_with('`'))
            .take_while(|l| !l.trim().is_empty())
            .collect::<Vec<_>>()
            .join(" ");
        // The first ". " that ends a sentence (not "Fig. 7" or "e.g. a cup").
        let end = prose
            .match_indices(". ")
            .find(|(i, _)| {
                let word = prose[..*i].rsplit(' ').next().unwrap_or("");
                !["Fig", "e.g", "i.e", "cf", "vs", "Eq", "No"].contains(&word)
            })
            .map_or(prose.len(), |(i, _)| i + 1);
        let first = prose[..end].replace('`', "");
        match first.char_indices().nth(110) {
            Some((cut, _)) => format!("{}…", first[..cut].trim_end()),
            None => first,
        }
    }

    /// The example blocks' source, as written (checks included).
    pub fn examples(&self) -> Vec<&str> {
        crate::examples::scheme_blocks(&self.body)
    }

    /// The entry as the REPL prints it: the body with the Markdown marks a terminal does
    /// not need removed.
    pub fn text(&self) -> String {
        let mut out = String::new();
        for line in self.body.trim().lines() {
            if line.starts_with("```") {
                continue;
            }
            out.push_str(&line.replace('`', ""));
            out.push('\n');
        }
        out
    }
}

fn parse(group: &'static str, text: &str) -> Vec<HelpEntry> {
    let mut entries = Vec::new();
    for chunk in text.split("\n## ").skip(1) {
        let (name, body) = chunk.split_once('\n').unwrap_or((chunk, ""));
        let signatures = body
            .lines()
            .skip_while(|l| l.trim().is_empty())
            .take_while(|l| l.trim_start().starts_with('`'))
            .map(|l| l.trim().replace('`', ""))
            .collect();
        entries.push(HelpEntry {
            name: name.trim().to_string(),
            group,
            signatures,
            body: body.trim_end().to_string(),
        });
    }
    entries
}

/// Every entry of every help file, in file order.
pub fn entries() -> &'static [HelpEntry] {
    static ENTRIES: OnceLock<Vec<HelpEntry>> = OnceLock::new();
    ENTRIES.get_or_init(|| {
        HELP_FILES
            .iter()
            .flat_map(|(group, text)| parse(group, text))
            .collect()
    })
}

/// The entry for `name`.
pub fn lookup(name: &str) -> Option<&'static HelpEntry> {
    entries().iter().find(|e| e.name == name)
}

/// Entries whose name contains `fragment`, then those whose text does (case ignored).
pub fn apropos(fragment: &str) -> Vec<&'static HelpEntry> {
    let f = fragment.to_lowercase();
    let mut by_name: Vec<_> = entries().iter().filter(|e| e.name.contains(&f)).collect();
    let by_text = entries()
        .iter()
        .filter(|e| !e.name.contains(&f) && e.body.to_lowercase().contains(&f));
    by_name.extend(by_text);
    by_name
}

/// Names closest to `name` (shared prefix, then edit distance), for "did you mean".
pub fn similar(name: &str) -> Vec<&'static str> {
    let mut scored: Vec<(usize, &'static str)> = entries()
        .iter()
        .map(|e| (distance(name, &e.name), e.name.as_str()))
        .filter(|(d, n)| *d <= 2.max(name.len() / 3) || n.starts_with(name))
        .collect();
    scored.sort();
    scored.into_iter().take(4).map(|(_, n)| n).collect()
}

fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// What `(help)` prints: how to ask, and the groups with their names.
pub fn overview() -> String {
    let mut out = String::from(
        "(help 'name) shows a function's signature, units and an example; \
         (help \"text\") lists the names about text; (apropos \"text\") returns them.\n",
    );
    for (group, _) in HELP_FILES {
        let names: Vec<&str> = entries()
            .iter()
            .filter(|e| e.group == *group)
            .map(|e| e.name.as_str())
            .collect();
        out.push_str(&format!("\n{group} ({}):\n", names.len()));
        let mut line = String::from(" ");
        for n in names {
            if line.len() + n.len() > 88 {
                out.push_str(&line);
                out.push('\n');
                line = String::from(" ");
            }
            line.push(' ');
            line.push_str(n);
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// What `(help 'name)` prints, or the error it raises (with the closest names).
pub fn help_text_for(name: &str) -> Result<String, String> {
    help_text(&SteelVal::SymbolV(name.into()))
}

/// What `(help "fragment")` prints: matching names with their first sentence.
pub fn apropos_text(fragment: &str) -> Result<String, String> {
    help_text(&SteelVal::StringV(fragment.into()))
}

/// What `(help x)` prints for a symbol or a string.
fn help_text(query: &SteelVal) -> Result<String, String> {
    match query {
        SteelVal::SymbolV(s) => match lookup(s) {
            Some(e) => Ok(format!("{}  [{}]\n\n{}", e.name, e.group, e.text())),
            None => {
                let near = similar(s);
                let hint = if near.is_empty() {
                    "; (help \"text\") searches the descriptions".to_string()
                } else {
                    format!("; did you mean: {}", near.join(", "))
                };
                Err(format!("help: no entry for {s}{hint}"))
            }
        },
        SteelVal::StringV(s) => {
            let found = apropos(s);
            if found.is_empty() {
                return Err(format!(
                    "help: nothing mentions {:?}; (help) lists every name",
                    s.as_str()
                ));
            }
            let width = found.iter().map(|e| e.name.len()).max().unwrap_or(0);
            Ok(found
                .iter()
                .map(|e| format!("{:width$}  {}\n", e.name, e.summary()))
                .collect())
        }
        other => Err(format!(
            "help: expected a quoted name such as 'stable? or a string to search for, got {}",
            show(other)
        )),
    }
}

/// The `spatula/help` module: `%help` (behind lib/explain.scm's `help` form, which
/// replaces Steel's own `help` macro), `apropos`, and what `explain` prints.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/help");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("%help", "[name-or-text]", help),
    native!("apropos", "text", apropos_names),
    native!("%explanation", "predicate arguments", explanation),
    native!("%explain-designator", "designator", explain_designator),
];

fn help(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let text = match a.first() {
        None => overview(),
        Some(q) => help_text(q).map_err(error)?,
    };
    super::base::print_text(&text)?;
    Ok(SteelVal::Void)
}

fn apropos_names(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let SteelVal::StringV(s) = &a[0] else {
        return Err(error(format!(
            "apropos: expected a string to search for, got {}",
            show(&a[0])
        )));
    };
    let names: Vec<&str> = apropos(s).into_iter().map(|e| e.name.as_str()).collect();
    Ok(symbols(&names))
}

/// `(explain expr)` (lib/explain.scm) hands the predicate's name and its evaluated
/// arguments here.
fn explanation(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "explain";
    let SteelVal::SymbolV(p) = &a[0] else {
        return Err(error(format!(
            "{F}: expected a predicate name, got {}",
            show(&a[0])
        )));
    };
    let args = super::convert::list(F, "the arguments", &a[1])?;
    let need = |n: usize| -> SResult<()> {
        if args.len() == n {
            Ok(())
        } else {
            Err(error(format!(
                "{F}: ({p} ...) takes {n} arguments here, got {}",
                args.len()
            )))
        }
    };
    let text = match p.as_str() {
        "stable?" => {
            need(2)?;
            let w = world(F, &args[0])?;
            let o = name(F, "the object", &args[1])?;
            let params = current_state().lock().checks.physics;
            explain_stable(&w, &o, &params)
        }
        "visible?" => {
            need(3)?;
            let w = world(F, &args[0])?;
            let c = super::render::camera_arg(F, &args[1])?;
            let o = name(F, "the object", &args[2])?;
            let params = current_state().lock().checks.visibility;
            explain_visible(&w, &c, &o, &params)
        }
        "reachable?" => {
            if !(3..=4).contains(&args.len()) {
                need(3)?;
            }
            let w = world(F, &args[0])?;
            let r = name(F, "the robot", &args[1])?;
            let o = name(F, "the object", &args[2])?;
            let arm = args.get(3).map(|v| name(F, "the arm", v)).transpose()?;
            let params = current_state().lock().checks.reach;
            explain_reachable(&w, &r, &o, arm.as_deref(), &params)
        }
        _ => return Ok(SteelVal::BoolV(false)),
    };
    let text = text.map_err(|e| error(format!("{F}: {e}")))?;
    Ok(SteelVal::StringV(text.into()))
}

fn explain_designator(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let Some(d) = super::convert::custom::<DesignatorValue>(&a[0]) else {
        return Err(error(format!(
            "explain: expected a designator, got {}",
            show(&a[0])
        )));
    };
    Ok(SteelVal::StringV(
        crate::designators::explain::explain(&d.0).into(),
    ))
}
