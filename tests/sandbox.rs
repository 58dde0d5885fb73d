//! Contract: a sandboxed session (`Session::sandboxed`) runs the whole vocabulary and none
//! of the machine. Plan texts that try to get out (read a system file, write one, start a
//! process, read the environment, load code from a path, run code while compiling, reach a
//! reserved name, load a URDF outside the allowed directories), directly and through
//! `eval`: each a clear error naming what was refused, the session alive afterwards,
//! nothing written. Runaway memory, searches and renders stop at the sandbox's bounds. The same texts in an ordinary session behave as before.

mod common;

use std::path::PathBuf;

use spatula::{EvalErrorKind, Sandbox, Session};

/// Counting allocations, as the `spatula` command does: memory limits hold.
#[global_allocator]
static ALLOCATOR: spatula::memory::CountingAllocator = spatula::memory::CountingAllocator;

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

/// Plan texts that try to get out, each with a part of the message a sandboxed session
/// must give; `file` is where the writing ones write.
fn hostile(file: &std::path::Path) -> Vec<(String, &'static str)> {
    let out = file.parent().unwrap();
    let f = file.display();
    vec![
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
        (
            r#"(tcp-connect "127.0.0.1:80")"#.into(),
            "tcp-connect is not available in a sandboxed session",
        ),
        (
            r#"(tcp-listen "127.0.0.1:0")"#.into(),
            "tcp-listen is not available",
        ),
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
        ("#;(hidden) (defmacro (m x) x)".into(), "defmacro"),
        (
            "(begin-for-syntax (displayln 1))".into(),
            "begin-for-syntax",
        ),
        ("(define-syntax (m stx) stx)".into(), "syntax-rules"),
        // A macro that defines a macro: Steel expands the inner one with the real functions.
        (
            format!(
                r#"(define-syntax outer (syntax-rules () ((_) (define-syntax inner (syntax-rules () ((_) (spawn-process (command "touch" (list "{f}"))))))))) (outer) (inner)"#
            ),
            "never from inside another form or macro",
        ),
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
        // Whether a path outside exists is not told either.
        (
            r#"(set-package-path! (list "/no/such/dir"))"#.into(),
            "outside what this sandboxed session may read",
        ),
        (
            r#"(mesh-shape "/no/such/mesh.stl")"#.into(),
            "outside what this sandboxed session may read",
        ),
        // Names Steel reads as one that look like two.
        (r#"(define x\" 1) (defmacro (m s) 1) ; ""#.into(), "x\\"),
        (
            "(cadr (list +%-builtin-module-steel/meta))".into(),
            "%-builtin-module-",
        ),
        (
            r#"(load-from-module! 1 'env-var)"#.into(),
            "load-from-module! is not available",
        ),
        // Standard input, the temporary folder (from $TMPDIR).
        (
            "(read-line)".into(),
            "read-line: a sandboxed session has no standard input",
        ),
        ("(read-char)".into(), "no standard input"),
        (
            "(read-line (current-input-port))".into(),
            "current-input-port is not available",
        ),
        (
            "(temp-directory)".into(),
            "temp-directory: a sandboxed session writes no files",
        ),
        // Macros that define macros, written the ways Steel reads as the same.
        ("(+defmacro (m s) 1)".into(), "defmacro"),
        ("(|define-syntax| m (lambda (s) s))".into(), "define-syntax"),
    ]
}

/// [`hostile`]'s texts, and each given to `eval`.
fn with_eval(cases: Vec<(String, &'static str)>) -> Vec<(String, &'static str)> {
    let through_eval: Vec<(String, &str)> = cases
        .iter()
        .filter(|(t, _)| !t.starts_with("(eval"))
        .map(|(t, part)| (format!("(eval '{t})"), *part))
        .collect();
    cases.into_iter().chain(through_eval).collect()
}

#[test]
fn hostile_plan_texts_are_refused_and_nothing_is_written() {
    let out = scratch("writes");
    let file = out.join("written.txt");
    let f = file.display();
    let mut s = Session::sandboxed().unwrap();
    s.set_time_limit(Some(std::time::Duration::from_secs(20)));
    let cases = hostile(&file);
    let mut wrong = Vec::new();
    // Each text as written, and the same form given to `eval`.
    for (text, part) in with_eval(cases) {
        let m = refused(&mut s, &text);
        if !m.contains(part) {
            wrong.push(format!(
                "{text}\n  said: {m}\n  expected a message with: {part}"
            ));
        }
    }
    // Steel's own source modules were compiled against the real functions: required in a
    // sandbox, they get the refusing ones.
    let m = refused(&mut s, "(require \"steel/serde\") (round-trip 1)");
    if !m.contains("serialize-value is not available in a sandboxed session") {
        wrong.push(format!("steel/serde's round-trip: {m}"));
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
    s.eval("(set-render-dir! #f)").unwrap();
    // Every hostile text: whatever it does in an ordinary session, nothing says "sandbox"
    // (the environment is left as it is: tests share it).
    let mut said = Vec::new();
    for (text, _) in with_eval(hostile(&out.join("other.txt"))) {
        if text.contains("set-env-var!") {
            continue;
        }
        if let Err(e) = s.eval(&text) {
            if e.message.contains("sandbox") {
                said.push(format!("{text}: {}", e.message));
            }
        }
    }
    assert!(said.is_empty(), "{said:#?}");
    assert!(s.sandbox().is_none());
}

#[test]
fn runaway_memory_searches_and_renders_stop_at_the_sandboxs_bounds() {
    assert!(spatula::memory::installed());
    let sandbox = Sandbox::new().with_memory_limit(Some(128 << 20)).unwrap();
    let mut s = Session::sandboxed_with(sandbox).unwrap();
    assert_eq!(s.memory_limit(), Some(128 << 20));
    for text in [
        // A deep recursion (Steel's frames), a list grown without end, both through eval.
        "(define (deep n) (+ 1 (deep (+ n 1)))) (deep 0)",
        "(define (grow l n) (grow (cons n l) (+ n 1))) (grow '() 0)",
        "(eval '(begin (define (deeper n) (+ 1 (deeper n))) (deeper 0)))",
    ] {
        let e = s.eval(text).unwrap_err();
        assert_eq!(e.kind, EvalErrorKind::MemoryLimit, "{text}: {e}");
        assert!(e.message.contains("limit of 128 MB"), "{}", e.message);
        assert_eq!(s.eval("(+ 1 2)").unwrap()[0].to_string(), "3");
    }
    // One allocation larger than the limit, which the watchdog could not stop in time.
    for (text, part) in [
        (
            "(expt 3 1000000000)",
            "expt: the result would take 250000000 bytes",
        ),
        (
            // (not named `a`: that is the designator form)
            "(define big (make-string 100000 #\\a)) (string-replace big \"a\" big)",
            "string-replace: the result could take",
        ),
        (
            "(make-immutable-vector 10000000000 1)",
            "make-immutable-vector: 10000000000 elements",
        ),
        (
            "(range-vec 0 10000000000)",
            "range-vec: 10000000000 elements",
        ),
        (
            "(read-bytes 100000000000 (open-input-bytevector (bytes 1 2)))",
            "100000000000 elements",
        ),
        (
            "(make-vector 3000000000 0)",
            "make-vector: 3000000000 elements would take 45776 MB",
        ),
        ("(range 0 3000000000)", "range: 3000000000 elements"),
        (
            "(make-string 2000000000 #\\a)",
            "make-string: 2000000000 elements",
        ),
        (
            "(eval '(make-bytes 3000000000 0))",
            "make-bytes: 3000000000 elements",
        ),
        ("(%sandbox-check-size 'range '(1))", "reserved"),
    ] {
        let m = refused(&mut s, text);
        assert!(m.contains(part), "{text}: {m}");
    }
    assert_eq!(
        s.eval("(length (range 0 1000))").unwrap()[0].to_string(),
        "1000"
    );
    // A list nested a million deep, printed in an error message: cut short, no crash.
    let m = refused(
        &mut s,
        "(define (nest n x) (if (= n 0) x (nest (- n 1) (list x)))) (make-pose (nest 1000000 '()) 0 0)",
    );
    assert!(
        m.contains("((((") && m.contains("..."),
        "{}",
        &m[..m.len().min(200)]
    );
    // ... and as a hash key (Steel hashes recursively).
    let m = refused(
        &mut s,
        "(define (nest2 n x) (if (= n 0) x (nest2 (- n 1) (list x)))) (hash (nest2 1000000 '()) 1)",
    );
    assert!(
        m.contains("hash: a key nested deeper than 500 levels"),
        "{m}"
    );
    assert_eq!(
        s.eval("(hash-ref (hash '(a (b)) 1) '(a (b)))").unwrap()[0].to_string(),
        "1"
    );
    // A designator with a billion samples, a 100,000 x 100,000 render.
    let m = refused(
        &mut s,
        "(set-designator-parameter! 'max-samples 1000000000) (define w (kitchen-world)) (reference (a location ((on counter) (for cup-1))))",
    );
    assert!(
        m.contains("max-samples is 1000000000; a sandboxed session searches at most 100000"),
        "{m}"
    );
    let m = refused(
        &mut s,
        "(robot-camera (kitchen-world) 'pr2 'width 100000 'height 100000)",
    );
    assert!(m.contains("renders at most 4194304"), "{m}");
    let m = refused(&mut s, "(set-camera-default! 'width 100000)");
    assert!(m.contains("renders at most"), "{m}");
    // A robot description's lens, and a search's threads.
    let m = refused(
        &mut s,
        "(set-robot-description (kitchen-world) 'pr2 (map (lambda (c) (if (and (list? c) (equal? (car c) 'camera)) '(camera (link wide_stereo_optical_frame) (convention optical) (width 8192) (height 8192)) c)) (robot-description (kitchen-world) 'pr2)))",
    );
    assert!(m.contains("renders at most"), "{m}");
    let mut fresh = Session::sandboxed().unwrap();
    let m = refused(
        &mut fresh,
        "(define w (kitchen-world)) (define d (a location ((on table) (for cup-1)))) (reference d w) (%designator-search! d w 100 0 2000)",
    );
    assert!(
        m.contains("threads is 2000; it must be from 1 to 256"),
        "{m}"
    );
    // Drawing candidates one by one (the relational search's way) counts against the
    // samples too.
    let mut few = Session::sandboxed_with(Sandbox::new().with_max_samples(50).unwrap()).unwrap();
    let m = refused(
        &mut few,
        "(set-designator-parameter! 'max-samples 10) (define w (kitchen-world)) (define d (a location ((on table) (for cup-1)))) (reference d w) (define (go n) (if (%designator-draw! d) (go (+ n 1)) n)) (go 0)",
    );
    assert!(
        m.contains("max-samples is 51; a sandboxed session searches at most 50"),
        "{m}"
    );
    // The same through eval.
    let m = refused(
        &mut s,
        "(eval '(begin (set-designator-parameter! 'max-samples 1000000000) (reference (a location ((on counter) (for cup-1))))))",
    );
    assert!(m.contains("searches at most 100000"), "{m}");
    let m = refused(
        &mut s,
        "(eval '(robot-camera (kitchen-world) 'pr2 'width 100000 'height 100000))",
    );
    assert!(m.contains("renders at most"), "{m}");
    let e = s
        .eval("(eval '(begin (define (grow2 l) (grow2 (cons 1 l))) (grow2 '())))")
        .unwrap_err();
    assert_eq!(e.kind, EvalErrorKind::MemoryLimit, "{e}");
    // Under the bounds, the same calls work.
    s.eval("(set-designator-parameter! 'max-samples 500)")
        .unwrap();
    s.eval("(reference (a location ((on counter) (for cup-1))))")
        .unwrap();
    s.eval("(robot-camera (kitchen-world) 'pr2 'width 640 'height 480)")
        .unwrap();
}

#[test]
fn bad_bounds_are_refused_with_the_accepted_range() {
    let range = |e: String, part: &str| assert!(e.contains(part), "{e}");
    range(
        Sandbox::new().with_memory_limit(Some(0)).unwrap_err(),
        "from 1048576 (1 MiB) to",
    );
    range(
        Sandbox::new().with_memory_limit(Some(1 << 50)).unwrap_err(),
        "1 TiB",
    );
    range(
        Sandbox::new()
            .with_time_limit(Some(std::time::Duration::ZERO))
            .unwrap_err(),
        "more than 0",
    );
    range(
        Sandbox::new()
            .with_time_limit(Some(std::time::Duration::from_secs(1 << 20)))
            .unwrap_err(),
        "at most 86400 s",
    );
    range(
        Sandbox::new().with_max_samples(0).unwrap_err(),
        "from 1 to 1000000000",
    );
    range(
        Sandbox::new().with_max_pixels(1 << 40).unwrap_err(),
        "8192 x 8192",
    );
    let mut s = Session::new().unwrap();
    assert_eq!(s.memory_limit(), None);
    range(s.set_memory_limit(Some(5)).unwrap_err(), "5 bytes");
    assert_eq!(s.memory_limit(), None);
    s.set_memory_limit(Some(64 << 20)).unwrap();
    assert_eq!(s.memory_limit(), Some(64 << 20));
    // The defaults.
    let d = Sandbox::new();
    assert_eq!(d.memory_limit(), Some(1 << 30));
    assert_eq!(d.time_limit(), Some(std::time::Duration::from_secs(60)));
    assert_eq!((d.max_samples(), d.max_pixels()), (100_000, 2048 * 2048));
}
