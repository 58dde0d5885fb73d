//! The REPL's short commands: a line starting with `,`.

use std::path::PathBuf;

use spatula::render::Backend;
use spatula::world::{Entity, Pose};
use spatula::Session;

/// The commands, as completion offers them.
pub const NAMES: &[&str] = &[",help", ",scene", ",links", ",render", ",doc", ",explain"];

const HELP: &str = "\
,scene            the current world's objects: name, type, position (m), yaw (rad)
,links [robot]    a robot's links and joints (default: the first robot)
,render [DIR]     pictures of the current world: the robot's view, from above, the ID image
,doc NAME         the same as (help 'NAME)
,explain EXPR     the same as (explain EXPR)
,help             this list
Tab completes names: the vocabulary and the current world's objects, links and joints.
(help) lists the vocabulary; (help 'name) shows one entry.";

/// Runs the command on `line` (which starts with `,`); the output is printed.
pub fn run(session: &mut Session, line: &str, renders: &mut usize) {
    let line = line.trim();
    let (cmd, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
    let rest = rest.trim();
    match cmd {
        ",help" | ",h" | ",?" => println!("{HELP}"),
        ",scene" | ",s" => print!("{}", scene(session)),
        ",links" => print!("{}", links(session, rest)),
        ",render" | ",r" => render(session, rest, renders),
        ",doc" | ",d" if !rest.is_empty() => eval_print(session, &format!("(help '{rest})")),
        ",explain" | ",e" if !rest.is_empty() => eval_print(session, &format!("(explain {rest})")),
        _ => eprintln!("error: unknown command {cmd}; ,help lists them"),
    }
}

fn eval_print(session: &mut Session, src: &str) {
    match session.eval(src) {
        Ok(values) => {
            for v in values.iter().filter(|v| !v.is_void()) {
                println!("{}", v.readable());
            }
        }
        Err(e) => eprintln!("error: {}", e.message),
    }
}

/// `,scene`: one line per object of the current world.
pub fn scene(session: &Session) -> String {
    let w = session.current_world();
    let names = w.names();
    let width = names.iter().map(|n| n.len()).max().unwrap_or(4);
    let rows: Vec<(String, String, Pose)> = names
        .iter()
        .enumerate()
        .filter_map(|(i, n)| {
            let o = w.object(n).ok()?;
            let kind = if o.articulation().is_some() {
                format!("{} (urdf)", o.type_name())
            } else {
                o.type_name().to_string()
            };
            Some((n.clone(), kind, w.entity_pose(Entity::Object(i))))
        })
        .collect();
    let kw = rows.iter().map(|(_, k, _)| k.len()).max().unwrap_or(4);
    let mut out = format!(
        "{} objects in (current-world):\n{:width$}  {:kw$} {:>7} {:>7} {:>7} {:>6}\n",
        names.len(),
        "name",
        "type",
        "x",
        "y",
        "z",
        "yaw"
    );
    for (n, kind, p) in rows {
        let [x, y, z] = p.xyz();
        out.push_str(&format!(
            "{n:width$}  {kind:kw$} {x:7.3} {y:7.3} {z:7.3} {:6.2}\n",
            p.yaw()
        ));
    }
    out
}

/// `,links [robot]`.
fn links(session: &mut Session, robot: &str) -> String {
    let w = session.current_world();
    let robot = if robot.is_empty() {
        match spatula::pictures::robot_camera(&w, Default::default()) {
            Some((r, _)) => r,
            None => return "the current world has no robot\n".to_string(),
        }
    } else {
        robot.to_string()
    };
    let src = format!(
        "(list (link-names (current-world) '{robot}) (joint-names (current-world) '{robot}))"
    );
    match session.eval(&src) {
        Ok(v) => {
            let lists = v.last().and_then(|v| v.as_list()).unwrap_or_default();
            let names = |k: usize| -> Vec<String> {
                lists
                    .get(k)
                    .and_then(|l| l.as_list())
                    .unwrap_or_default()
                    .iter()
                    .filter_map(|n| n.as_str())
                    .collect()
            };
            let (l, j) = (names(0), names(1));
            format!(
                "{robot}: {} links\n  {}\n{} joints\n  {}\n",
                l.len(),
                l.join(" "),
                j.len(),
                j.join(" ")
            )
        }
        Err(e) => format!("error: {}\n", e.message),
    }
}

/// `,render [DIR]`: writes the pictures and prints their paths.
fn render(session: &mut Session, dir: &str, renders: &mut usize) {
    if session.sandbox().is_some() {
        eprintln!("error: ,render writes pictures, and a sandboxed session writes no files");
        return;
    }
    let dir = if dir.is_empty() {
        std::env::temp_dir().join("spatula-render")
    } else {
        PathBuf::from(dir)
    };
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("error: cannot make {}: {e}", dir.display());
        return;
    }
    *renders += 1;
    let stem = format!("world-{}", *renders);
    let w = session.current_world();
    match spatula::pictures::write_views(&w, &dir, &stem, Backend::from_env()) {
        Ok(paths) => {
            for p in paths {
                println!("{}", p.display());
            }
        }
        Err(e) => eprintln!("error: {e}"),
    }
}
