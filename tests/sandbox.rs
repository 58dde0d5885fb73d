//! Contract: a sandboxed session (`Session::sandboxed`) runs the whole vocabulary and none
//! of the machine. Plan texts that try to get out (read a system file, write one, start a
//! process, read the environment, load code from a path, run code while compiling, reach a
//! reserved name, load a URDF outside the allowed directories), directly and through
//! `eval`: each a clear error naming what was refused, the session alive afterwards,
//! nothing written. The same texts in an ordinary session behave as before.

mod common;

use std::path::PathBuf;

use spatula::{Sandbox, Session};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spatula-sandbox-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The error `text` gives in `s`, which must stay usable afterwards.
fn refused(s: &mut Session, text: &str) -> String {
    let e = match s.eval(text) {
        Ok(v) => panic!("{text}: not refused, gave {v:?}"),
        Err(e) => e,
    };
    let alive = s.eval("(+ 1 2)").expect("the session survives");
    assert_eq!(alive.last().unwrap().to_string(), "3");
    e.message
}

#[test]
fn hostile_plan_texts_are_refused_and_nothing_is_written() {
    let out = scratch("writes");
    let file = out.join("written.txt");
    let f = file.display();
    let mut s = Session::sandboxed().unwrap();
    s.set_time_limit(Some(std::time::Duration::from_secs(20)));
    let cases: Vec<(String, &str)> = vec![
        // Reading a system file.
        (r#"(open-input-file "/etc/passwd")"#.into(), "sandbox"),
        (
            r#"(read-port-to-string (open-input-file "/etc/hostname"))"#.into(),
            "sandbox",
        ),
        (
            r#"(load "/etc/passwd")"#.into(),
            "load is not available in a sandboxed session",
        ),
        // Writing a file.
        (format!(r#"(open-output-file "{f}")"#), "sandbox"),
        (
            format!(r#"(with-output-to-file "{f}" (lambda () (display 1)))"#),
            "sandbox",
        ),
        (
            format!(r#"(close-output-port (open-output-file "{f}"))"#),
            "sandbox",
        ),
        (
            format!(r#"(render-png (kitchen-world) (robot-camera (kitchen-world) 'pr2) "{f}")"#),
            "render-png: a sandboxed session writes no files",
        ),
        (
            format!(r#"(path-png (kitchen-world) (list (pose (kitchen-world) 'pr2)) "{f}")"#),
            "path-png: a sandboxed session writes no files",
        ),
        (
            format!(r#"(set-render-dir! "{}")"#, out.display()),
            "writes no files",
        ),
        // Processes and the environment.
        (
            format!(r#"(spawn-process (command "touch" (list "{f}")))"#),
            "is not available in a sandboxed session",
        ),
        (
            r#"(env-var "HOME")"#.into(),
            "env-var is not available in a sandboxed session",
        ),
        (
            r#"(set-env-var! "SPATULA_X" "1")"#.into(),
            "set-env-var! is not available",
        ),
        // Engines inside the engine, code from strings.
        (
            r#"(run! (Engine::new) "(+ 1 2)")"#.into(),
            "is not available in a sandboxed session",
        ),
        (
            r#"(eval-string "(+ 1 2)")"#.into(),
            "eval-string is not available",
        ),
        (
            r#"(%list-modules!)"#.into(),
            "%list-modules! is not available",
        ),
        // Network and modules.
        ("(require-builtin steel/tcp)".into(), "require-builtin"),
        (
            r#"(require "/etc/passwd")"#.into(),
            "\"/etc/passwd\": a sandboxed session requires only",
        ),
        (
            r#"(require "some/plan-library.scm")"#.into(),
            "some/plan-library.scm\": a sandboxed",
        ),
        // Code run while compiling, reserved names.
        ("(defmacro (m x) x)".into(), "defmacro"),
        (
            "(begin-for-syntax (displayln 1))".into(),
            "begin-for-syntax",
        ),
        ("(define-syntax (m stx) stx)".into(), "syntax-rules"),
        (r#"(#%prim.spawn-process 1)"#.into(), "#%prim.spawn-process"),
        // Through eval.
        (
            r#"(eval '(open-input-file "/etc/passwd"))"#.into(),
            "sandbox",
        ),
        (
            r#"(eval '(env-var "HOME"))"#.into(),
            "env-var is not available",
        ),
        (r#"(eval '(defmacro (m x) x))"#.into(), "defmacro"),
        (r#"(eval '(require "/etc/passwd"))"#.into(), "/etc/passwd"),
        (
            r##"(eval (list (string->symbol "#%prim.spawn-process") 1))"##.into(),
            "#%prim.spawn-process",
        ),
        (
            format!(
                r#"(eval (list 'render-png '(kitchen-world) '(robot-camera (kitchen-world) 'pr2) "{f}"))"#
            ),
            "writes no files",
        ),
        // spatula's own file readers.
        (
            r#"(assert-urdf (make-world) 'x "/etc/passwd" '((0 0 0) (0 0 0 1)))"#.into(),
            "outside what this sandboxed session may read",
        ),
        (
            r#"(mesh-shape "/etc/passwd")"#.into(),
            "outside what this sandboxed session may read",
        ),
        (
            r#"(set-package-path! (list "/etc"))"#.into(),
            "outside what this sandboxed session may read",
        ),
    ];
    let mut wrong = Vec::new();
    for (text, part) in &cases {
        let m = refused(&mut s, text);
        if !m.contains(part) {
            wrong.push(format!(
                "{text}\n  said: {m}\n  expected a message with: {part}"
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(!file.exists(), "a sandboxed text wrote {f}");
    assert_eq!(
        std::fs::read_dir(&out).unwrap().count(),
        0,
        "something was written in {}",
        out.display()
    );
    assert!(std::env::var_os("SPATULA_X").is_none());
}

#[test]
fn a_sandboxed_session_has_the_vocabulary() {
    let mut s = Session::sandboxed().unwrap();
    let last = |s: &mut Session, text: &str| s.eval(text).unwrap().last().unwrap().to_string();
    assert_eq!(last(&mut s, "(stable? (kitchen-world) 'cup-1)"), "#t");
    assert_eq!(last(&mut s, "(eval '(+ 1 2))"), "3");
    assert_eq!(
        last(
            &mut s,
            "(define-syntax twice (syntax-rules () ((_ e) (+ e e)))) (twice 4)"
        ),
        "8"
    );
    s.eval("(help 'stable?)").unwrap();
    assert!(last(&mut s, "(apropos \"stable\")").contains("stable?"));
    // A plan: a designator resolved in the kitchen.
    let v = last(
        &mut s,
        "(define w (kitchen-world)) (pose? (reference (a location ((on counter) (for cup-1)))))",
    );
    assert_eq!(v, "#t");
    // An error is an ordinary error, and the session goes on.
    let e = s.eval("(stable? (kitchen-world) 'cup1)").unwrap_err();
    assert!(e.message.contains("cup1"), "{}", e.message);
    assert!(s.sandbox().is_some());
    assert!(Session::new().unwrap().sandbox().is_none());
}

#[test]
fn a_sandbox_reads_urdfs_and_meshes_only_under_the_allowed_directories() {
    let Some(pybullet) = common::pybullet_dir() else {
        return;
    };
    let sandbox = Sandbox::new()
        .allow_reading(pybullet.join("table"))
        .unwrap();
    let mut s = Session::sandboxed_with(sandbox).unwrap();
    let table = pybullet.join("table/table.urdf");
    let ok = s
        .eval(&format!(
            r#"(object-names (assert-urdf (make-world) 'table "{}" '((0 0 0) (0 0 0 1))))"#,
            table.display()
        ))
        .unwrap();
    assert_eq!(ok.last().unwrap().to_string(), "(table)");
    // Beside it, not allowed.
    let tray = pybullet.join("tray/traybox.urdf");
    let e = s
        .eval(&format!(
            r#"(assert-urdf (make-world) 'tray "{}" '((0 0 0) (0 0 0 1)))"#,
            tray.display()
        ))
        .unwrap_err();
    assert!(
        e.message
            .contains("outside what this sandboxed session may read"),
        "{}",
        e.message
    );
    assert!(
        e.message.contains(
            &pybullet
                .join("table")
                .canonicalize()
                .unwrap()
                .display()
                .to_string()
        ),
        "{}",
        e.message
    );
    // A URDF inside that names a mesh outside: the mesh is not read.
    let dir = scratch("urdf");
    let mesh = pybullet.join("cube.obj").canonicalize().unwrap();
    std::fs::write(
        dir.join("outside.urdf"),
        format!(
            r#"<robot name="o"><link name="l"><collision><geometry><mesh filename="file://{}"/></geometry></collision></link></robot>"#,
            mesh.display()
        ),
    )
    .unwrap();
    let mut s = Session::sandboxed_with(Sandbox::new().allow_reading(&dir).unwrap()).unwrap();
    let e = s
        .eval(&format!(
            r#"(assert-urdf (make-world) 'o "{}" '((0 0 0) (0 0 0 1)))"#,
            dir.join("outside.urdf").display()
        ))
        .unwrap_err();
    assert!(
        e.message.contains("outside the directories it may read"),
        "{}",
        e.message
    );
    // An ordinary session reads it.
    let mut plain = Session::new().unwrap();
    plain
        .eval(&format!(
            r#"(assert-urdf (make-world) 'o "{}" '((0 0 0) (0 0 0 1)))"#,
            dir.join("outside.urdf").display()
        ))
        .unwrap();
}

#[test]
fn the_same_texts_outside_the_sandbox_behave_as_before() {
    let out = scratch("plain");
    let file = out.join("written.txt");
    let mut s = Session::new().unwrap();
    s.eval(&format!(
        r#"(close-output-port (open-output-file "{}"))"#,
        file.display()
    ))
    .unwrap();
    assert!(file.exists());
    let home = s.eval(r#"(env-var "PATH")"#).unwrap();
    assert!(home.last().unwrap().to_string().contains('/'));
    let v = s.eval("(eval '(+ 1 2))").unwrap();
    assert_eq!(v.last().unwrap().to_string(), "3");
    s.eval(&format!(r#"(set-render-dir! "{}")"#, out.display()))
        .unwrap();
}
