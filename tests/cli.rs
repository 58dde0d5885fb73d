//! Contract: the `spatula` command's `run`, `test` and `repl` behave as the README says:
//! exit codes, located error messages, the `N passed, N failed` line, and a REPL that
//! survives errors.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn spatula() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_spatula"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spatula-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn run_the_demo_plan() {
    let out = spatula()
        .args(["run", "plans/mug-on-plate.scm"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("three stable poses for mug-1 on plate-1:"),
        "{stdout}"
    );
    assert!(stdout.contains("mug-1 stable there? #t"), "{stdout}");
    assert!(stdout.contains("mug-1 stable on the rim? #f"), "{stdout}");
}

#[test]
fn run_is_reproducible_per_seed() {
    let run = |seed: &str| {
        let out = spatula()
            .args(["--seed", seed, "run", "plans/mug-on-plate.scm"])
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout).to_string()
    };
    assert_eq!(run("3"), run("3"));
    assert_ne!(run("3"), run("4"));
}

#[test]
fn run_reports_errors_with_their_location_and_fails() {
    let f = temp_file(
        "bad.scm",
        "(define w (kitchen-world))\n\n(stable? w 'mgu)\n",
    );
    let out = spatula().arg("run").arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("bad.scm:3:2: stable?: no object `mgu`"),
        "{stderr}"
    );
}

#[test]
fn a_sandboxed_run_runs_plans_and_refuses_the_machine() {
    let out = spatula()
        .args(["run", "--sandbox", "plans/mug-on-plate.scm"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("mug-1 stable there? #t"), "{stdout}");
    let f = temp_file("env.scm", "(displayln 1)\n(env-var \"HOME\")\n");
    let out = spatula()
        .args(["run", "--sandbox"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("env.scm:2:2: env-var is not available in a sandboxed session"),
        "{stderr}"
    );
    // The same file outside the sandbox runs.
    let out = spatula().arg("run").arg(&f).output().unwrap();
    assert!(out.status.success());
    // Pictures are files: not with --sandbox; --allow-read only with it.
    let out = spatula()
        .args([
            "run",
            "--sandbox",
            "--render",
            "/tmp/x",
            "plans/mug-on-plate.scm",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("writes no files"));
    let out = spatula()
        .args(["run", "--allow-read", "/tmp", "plans/mug-on-plate.scm"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--sandbox"));
    // Bad limits: negative, zero, absurd; each refused with what is accepted.
    for (mb, says) in [
        ("-5", "a positive number of megabytes, got -5"),
        ("0", "a positive number of megabytes, got 0"),
        ("1e12", "1 TiB"),
    ] {
        let out = spatula()
            .args([
                "run",
                "--sandbox",
                &format!("--memory-limit={mb}"),
                "plans/mug-on-plate.scm",
            ])
            .output()
            .unwrap();
        assert!(!out.status.success(), "--memory-limit {mb}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(says), "--memory-limit {mb}: {stderr}");
    }
}

#[test]
fn run_quotes_the_failing_line_as_written() {
    // The next form's position marker goes at the end of this line: not in the report.
    let f = temp_file("inner.scm", "(define (f n) (car n))\n(f 0)\n");
    let out = spatula().arg("run").arg(&f).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("1 │ (define (f n) (car n))\n"), "{stderr}");
    assert!(!stderr.contains("%at-form"), "{stderr}");
}

#[test]
fn run_of_a_missing_file_fails() {
    let out = spatula()
        .args(["run", "no/such/plan.scm"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read no/such/plan.scm"));
}

#[test]
fn test_names_lines_goes_on_past_an_error_and_compares_floats_with_a_tolerance() {
    let dir = std::env::temp_dir().join(format!("spatula-cli-lines-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("c.scm"),
        ";; three tests and a stray error\n(test-approx \"float\" (+ 0.1 0.2) 0.3)\n(car '())\n\n(test \"after the error\"\n  (+ 1 1) 3)\n(test-approx \"pose\" '((1 2 3.0000001) (0 0 0 1)) '((1 2 3) (0 0 0 1)))\n",
    )
    .unwrap();
    let out = spatula().arg("test").arg(&dir).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    // The error outside a test is reported with its line; the file goes on.
    assert!(stdout.contains("c.scm:3: "), "{stdout}");
    assert!(stdout.contains("FAIL after the error (line 5)"), "{stdout}");
    assert!(
        stdout.trim_end().ends_with("2 passed, 2 failed"),
        "{stdout}"
    );
}

#[test]
fn test_counts_passes_and_failures() {
    let dir = std::env::temp_dir().join(format!("spatula-cli-tests-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("a.scm"),
        "(test \"sum\" (+ 1 1) 2)\n(test \"list\" (list 1) '(1))\n",
    )
    .unwrap();
    let out = spatula().arg("test").arg(&dir).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(
        stdout.trim_end().ends_with("2 passed, 0 failed"),
        "{stdout}"
    );

    std::fs::write(dir.join("b.scm"), "(test \"wrong\" (car '(1 2)) 2)\n").unwrap();
    let out = spatula().arg("test").arg(&dir).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("FAIL wrong (line 1)"), "{stdout}");
    assert!(
        stdout.contains("expected: 2") && stdout.contains("computed: 1"),
        "{stdout}"
    );
    assert!(
        stdout.trim_end().ends_with("2 passed, 1 failed"),
        "{stdout}"
    );
}

#[test]
fn test_runs_the_projects_own_scheme_suite() {
    let out = spatula().args(["test", "tests/scheme"]).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(stdout.trim_end().ends_with(" 0 failed"), "{stdout}");
}

#[test]
fn the_repl_survives_errors_and_reads_multi_line_input() {
    let (stdout, stderr) = repl(
        "(define w (kitchen-world))\n(stable? w 'mgu)\n(stable? w\n  'cup-1)\n(object-type w 'bowl-1)\n",
    );
    assert!(stderr.contains("no object `mgu`"), "{stderr}");
    assert!(stdout.contains("#t"), "{stdout}");
    assert!(stdout.contains("bowl"), "{stdout}");
}

#[test]
fn a_sandboxed_repl_has_the_vocabulary_and_none_of_the_machine() {
    let dir = std::env::temp_dir().join(format!("spatula-cli-render-{}", std::process::id()));
    let (stdout, stderr) = repl_with(
        &["--sandbox"],
        &format!(
            "(stable? (kitchen-world) 'cup-1)\n(env-var \"HOME\")\n,render {}\n(+ 1 2)\n",
            dir.display()
        ),
    );
    assert!(stdout.contains("#t"), "{stdout}");
    assert!(stdout.contains('3'), "{stdout}");
    assert!(
        stderr.contains("env-var is not available in a sandboxed session"),
        "{stderr}"
    );
    assert!(
        stderr.contains(",render writes pictures, and a sandboxed session writes no files"),
        "{stderr}"
    );
    assert!(!dir.exists(), "the sandboxed REPL wrote {}", dir.display());
}

/// A failure raised inside the plan library is shown by its message, once, with no lines of
/// spatula's own Scheme; an error in the input points at the input's line.
#[test]
fn the_repl_shows_each_message_once_and_only_the_users_lines() {
    let (_, stderr) = repl(
        "(top-level (perform (an action ((type putting-down) (object cup-1) (location ((1.3 0.3 0.9) (0 0 0 1)))))))\n(stable? (kitchen-world) 'mgu)\n",
    );
    assert_eq!(
        stderr
            .matches("not holding cup-1; pick it up first")
            .count(),
        1,
        "{stderr}"
    );
    assert!(
        stderr.contains("error: unhandled failure: manipulation-failure: not holding cup-1"),
        "{stderr}"
    );
    assert!(!stderr.contains("spatula/"), "{stderr}");
    assert!(!stderr.contains("error["), "{stderr}");
    assert_eq!(stderr.matches("no object `mgu`").count(), 1, "{stderr}");
    assert!(stderr.contains("┌─ <input>:1:2"), "{stderr}");
}

/// Runs the REPL on `input` (standard input, not a terminal); it must exit 0.
fn repl(input: &str) -> (String, String) {
    repl_with(&[], input)
}

fn repl_with(flags: &[&str], input: &str) -> (String, String) {
    let mut child = spatula()
        .arg("repl")
        .args(flags)
        .env("SPATULA_HISTORY", temp_file("history", "").as_os_str())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{stdout}\n{stderr}");
    (stdout, stderr)
}

#[test]
fn the_repl_helps_explains_and_has_short_commands() {
    let dir = std::env::temp_dir().join(format!("spatula-cli-render-{}", std::process::id()));
    let (stdout, stderr) = repl(&format!(
        "(help 'stable?)\n(help \"occlu\")\n(explain (reachable? (kitchen-world) 'pr2 'plate-1))\n,scene\n,render {}\n(make-pose 1 2 3 0.5)\n,nope\n",
        dir.display()
    ));
    // help: the entry's signature and example; apropos: names with a summary.
    assert!(stdout.contains("(stable? world object)"), "{stdout}");
    assert!(stdout.contains("occluders "), "{stdout}");
    // explain: the verdict's numbers, then the value.
    assert!(
        stdout.contains("plate-1 is out of reach of pr2"),
        "{stdout}"
    );
    assert!(stdout.contains("position error"), "{stdout}");
    // ,scene: one line per object with its type and position.
    let cup = stdout
        .lines()
        .find(|l| l.starts_with("cup-1 "))
        .expect("cup-1 listed");
    assert!(cup.contains(" cup ") && cup.contains("1.300"), "{cup}");
    // ,render: the pictures exist where it says.
    for f in ["world-1-robot.png", "world-1-above.png", "world-1-ids.png"] {
        assert!(stdout.contains(f), "{stdout}");
        assert!(dir.join(f).is_file(), "{f}");
    }
    // Results print rounded.
    assert!(
        stdout.contains("((1.0 2.0 3.0) (0.0 0.0 0.2474 0.9689))"),
        "{stdout}"
    );
    assert!(stderr.contains("unknown command ,nope"), "{stderr}");
}

#[test]
fn run_trace_prints_each_search_decision() {
    let f = temp_file(
        "trace.scm",
        "(set-designator-parameter! 'max-samples 4)
         (define d (a location ((on counter) (for bowl-1) (in-reach plate-1))))
         (with-handler (lambda (e) 'gave-up) (reference d))
         (reference (a location ((on counter) (for cup-1))))\n",
    );
    let out = spatula().args(["run", "--trace"]).arg(&f).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(
        stdout.contains(
            "search: (a location ((on counter) (for bowl-1) (in-reach plate-1))) for solution 1"
        ),
        "{stdout}"
    );
    assert_eq!(
        stdout
            .matches("turned down: left plate-1 out of reach")
            .count(),
        4,
        "{stdout}"
    );
    assert!(stdout.contains("gave up: no pose in 4 samples"), "{stdout}");
    assert!(
        stdout.contains("solution 1 (after 1 candidate(s))"),
        "{stdout}"
    );
    // Without --trace, nothing of it.
    let quiet = spatula().arg("run").arg(&f).output().unwrap();
    assert!(!String::from_utf8_lossy(&quiet.stdout).contains("search:"));
}

#[test]
fn help_lists_the_commands() {
    let out = spatula().arg("--help").output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    for c in ["repl", "run", "render", "test", "bench", "--seed"] {
        assert!(stdout.contains(c), "{stdout}");
    }
    assert!(Path::new(env!("CARGO_BIN_EXE_spatula")).exists());
}

#[test]
fn forcing_the_gpu_without_an_adapter_says_what_to_install() {
    // No Vulkan driver here: asking wgpu for Vulkan only finds no adapter.
    let f = temp_file(
        "gpu.scm",
        "(set-render-backend! 'gpu)\n(visible? (kitchen-world) (camera-at-link (kitchen-world) 'pr2 'wide_stereo_optical_frame) 'cup-1)\n",
    );
    let out = spatula()
        .arg("run")
        .arg(&f)
        .env("WGPU_BACKEND", "vulkan")
        .env("VK_ICD_FILENAMES", "/nonexistent.json")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.success() {
        eprintln!("skipped: a Vulkan adapter exists here");
        return;
    }
    assert!(
        stderr.contains("no GPU adapter for the `gpu` render backend"),
        "{stderr}"
    );
    assert!(stderr.contains("mesa-vulkan-drivers"), "{stderr}");
}

fn run_plan(args: &[&str]) -> (bool, String, String) {
    let out = spatula().args(args).output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

#[test]
fn the_pancake_plan_runs_to_completion_and_traces_its_decisions() {
    let dir = std::env::temp_dir().join(format!("spatula-pancake-{}", std::process::id()));
    let (ok, out, err) = run_plan(&[
        "run",
        "--render",
        dir.to_str().unwrap(),
        "plans/pancake.scm",
    ]);
    assert!(ok, "{out}\n{err}");
    assert!(out.contains("the pancake mix is mondamin"), "{out}");
    assert!(out.contains("poured mondamin onto pancake-maker"), "{out}");
    assert!(out.contains("flipped pancake-1 with spatula-1"), "{out}");
    assert!(out.contains("served: (plate-1)"), "{out}");
    assert!(
        out.contains("the mix stands on (counter), stable? #t"),
        "{out}"
    );
    // Every location decision says what it chose and how many samples it took.
    assert!(
        out.contains("(a location ((on counter) (for mondamin)"),
        "{out}"
    );
    assert!(out.contains("samples"), "{out}");
    // One picture per step that went through (a failed one, retried, has none), and one of
    // the path of every drive.
    let steps = out.lines().filter(|l| l.starts_with("step ")).count()
        - out
            .lines()
            .filter(|l| l.contains("; trying the next"))
            .count();
    let drives = out
        .lines()
        .filter(|l| l.starts_with("step ") && l.ends_with(": navigating"))
        .count();
    let files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let paths = files.iter().filter(|f| f.ends_with("-path.png")).count();
    assert!(
        steps >= 10 && files.len() - paths == steps && drives >= 1 && paths == drives,
        "{steps} steps, {drives} drives, pictures {files:?}"
    );
}

#[test]
fn the_set_table_plan_carries_the_mugs_on_the_tray() {
    let (ok, out, err) = run_plan(&["run", "plans/set-table.scm"]);
    assert!(ok, "{out}\n{err}");
    assert!(out.contains("carrying (mug-1 mug-2)"), "{out}");
    assert!(out.contains("on the tray: (table mug-1 mug-2)"), "{out}");
    assert!(out.contains("every object stable? #t"), "{out}");
    assert!(out.contains("(not-occluding mug-1)"), "{out}");
}

#[test]
fn the_panda_puts_each_object_into_the_tray_and_the_others_stay_in_view_and_reach() {
    let (ok, out, err) = run_plan(&["run", "plans/panda-table.scm"]);
    assert!(ok, "{out}\n{err}");
    assert!(out.contains("on the table: (mug lego duck)"), "{out}");
    assert!(out.contains("everything stable? #t"), "{out}");
    // Each place keeps what is still on the table visible and within reach.
    assert!(
        out.contains(
            "(a location ((on tray) (for mug) (in-reach mug) (visible lego) (visible duck) (in-reach lego) (in-reach duck)))"
        ),
        "{out}"
    );
    assert!(out.contains("done: #t"), "{out}");
    assert!(out.contains("in the tray: (mug lego duck)"), "{out}");
    assert!(out.contains("every object stable? #t"), "{out}");
    assert!(out.contains("parked with its hand open: 0.04"), "{out}");
    // The URDFs' warnings are printed once per file, on standard error.
    assert_eq!(err.matches("panda.urdf: 1 warning").count(), 1, "{err}");
    assert!(
        err.contains("massless frames (as in KDL): `panda_link8`"),
        "{err}"
    );
}

#[test]
fn check_urdf_prints_a_line_per_file_and_a_total() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/pybullet_data/xarm"
    );
    let (ok, out, err) = run_plan(&["check-urdf", dir, "tests/data/two-roots.urdf"]);
    assert!(!ok, "a refused file fails the command: {out}\n{err}");
    assert!(out.contains("ok     xarm6_with_gripper.urdf"), "{out}");
    assert!(
        out.contains("error  tests/data/two-roots.urdf: tests/data/two-roots.urdf: the links do not form a tree: 2 roots (base, stray, at lines 5, 12)"),
        "{out}"
    );
    assert!(
        out.contains("18 files: 17 loaded (17 clean, 0 with warnings), 1 refused"),
        "{out}"
    );
    let (ok, out, _) = run_plan(&["check-urdf", "--warnings", "tests/data/zero-mass.urdf"]);
    assert!(ok, "{out}");
    assert!(
        out.contains("warn   tests/data/zero-mass.urdf: 1 warning: links with mass 0"),
        "{out}"
    );
}

#[test]
fn an_unhandled_plan_failure_fails_the_run_and_shows_the_step() {
    let plan = temp_file(
        "failing-plan.scm",
        "(define x 1) ; the plan:\n\n  (top-level\n    (perform (an action ((type picking-up) (object bowl-1)))))\n",
    );
    let (ok, out, err) = run_plan(&["run", plan.to_str().unwrap()]);
    assert!(!ok, "{out}\n{err}");
    // Placed at the user's form that was running, not only inside spatula's library, and
    // the message said once.
    assert!(
        err.starts_with(&format!("{}:3:3: unhandled failure: ", plan.display())),
        "{err}"
    );
    assert!(err.contains("3 │   (top-level"), "{err}");
    assert_eq!(err.matches("is out of reach").count(), 1, "{err}");
    assert!(
        err.contains("object-not-reachable: bowl-1 is out of reach"),
        "{err}"
    );
    assert!(
        err.contains("designator: (an action ((type picking-up) (object bowl-1)))"),
        "{err}"
    );
    assert!(err.contains("plan step: step 1:"), "{err}");
}

#[test]
fn run_stops_at_its_time_limit_and_says_so() {
    let f = temp_file("spin.scm", "(define (spin n) (spin (+ n 1)))\n(spin 0)\n");
    let out = spatula()
        .args(["run", "--time-limit", "0.5"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("timeout: the evaluation ran past its time limit of 0.5 s")
            && !stderr.contains("Interrupted by user"),
        "{stderr}"
    );
    let bad = spatula()
        .args(["run", "--time-limit=-3"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("--time-limit must be a number of seconds")
    );
}

#[test]
fn run_reports_a_panic_inside_steel_and_fails() {
    // `(assert! #f)` panics Steel 0.8.3's host (../shared/notes/dependencies.md).
    let f = temp_file(
        "panics.scm",
        "(display \"before\")\n(newline)\n(assert! #f)\n",
    );
    let out = spatula().arg("run").arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("before"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("internal error (caught; the session is still usable)"),
        "{stderr}"
    );
    // The panic hook says nothing about a panic that becomes an error.
    assert!(!stderr.contains("panicked at"), "{stderr}");
}

#[test]
fn a_reader_panic_is_one_clean_error() {
    // mesh-loader panics on this file; spatula reports what it said, once.
    let dae = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fuzz/collada-missing-key.dae"
    );
    let f = temp_file("bad-mesh.scm", &format!("(mesh-shape {dae:?})\n"));
    let out = spatula().arg("run").arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("mesh-shape"), "{stderr}");
    assert!(!stderr.contains("panicked at"), "{stderr}");
    assert!(!stderr.contains("internal error"), "{stderr}");
}

#[test]
fn explain_of_an_inline_designator_explains_the_one_it_resolved() {
    let f = temp_file(
        "explain-inline.scm",
        "(explain (reference (a location ((on counter) (for cup-1)))))\n",
    );
    let out = spatula().arg("run").arg(&f).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    assert!(stdout.contains("Solution 1 of 1 found so far"), "{stdout}");
    assert!(!stdout.contains("Not resolved yet"), "{stdout}");
}

#[test]
fn explain_takes_inline_designators_ends_its_lines_and_hands_back_a_failure() {
    let file = temp_file(
        "explain.scm",
        "(explain (a location ((on counter) (for cup-1))))
(define f (explain (reference (a location ((on counter) (for cup-1) (in-reach plate-1))))))
(displayln \"returned: \" f)
(explain (stable? (current-world) 'cup-1))
(displayln \"next line\")
",
    );
    let (ok, out, err) = run_plan(&["run", file.to_str().unwrap()]);
    assert!(ok, "{out}\n{err}");
    assert!(out.contains("Not resolved yet"), "{out}");
    assert!(
        out.contains("The last search gave up: no pose in 500 samples"),
        "{out}"
    );
    assert!(
        out.contains("returned: #<failure location-not-found: no pose in 500 samples"),
        "{out}"
    );
    // Each explanation ends its line: what follows starts on a line of its own. (The cup
    // stands on the counter, so its verdict was read off the scene, not simulated.)
    assert!(
        out.contains("'shortcut #f to simulate).\nnext line"),
        "{out}"
    );
}

#[test]
fn run_reads_standard_input_and_pipes() {
    use std::io::Write;
    for name in ["-", "/dev/stdin"] {
        let mut child = spatula()
            .args(["run", name])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(b"(displayln (+ 1 2))")
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(out.status.success(), "{name}");
        assert_eq!(String::from_utf8_lossy(&out.stdout), "3\n", "{name}");
    }
}

/// The plans' traces are goldens (`tests/golden/trace-NAME.txt`): a change in what a plan
/// decides, where the robot stands, how far it drives, what a retry tried, shows as a diff.
/// `SPATULA_BLESS=1 cargo test --test cli` writes them anew.
#[test]
fn the_plans_traces_are_the_golden_ones() {
    let bless = std::env::var("SPATULA_BLESS").is_ok_and(|v| v == "1");
    let mut problems = Vec::new();
    for name in ["pancake", "mug-on-plate", "set-table", "panda-table"] {
        let out = spatula()
            .args(["run", &format!("plans/{name}.scm")])
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        assert!(
            out.status.success(),
            "{name}: {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let golden = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/golden")
            .join(format!("trace-{name}.txt"));
        if bless {
            std::fs::write(&golden, &stdout).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&golden).unwrap_or_default();
        if want != stdout {
            let n = want.lines().count().max(stdout.lines().count());
            let (k, (w, g)) = want
                .lines()
                .chain(std::iter::repeat("(end)"))
                .zip(stdout.lines().chain(std::iter::repeat("(end)")))
                .take(n)
                .enumerate()
                .find(|(_, (w, g))| w != g)
                .unwrap_or((n, ("(the line ends differ)", "")));
            problems.push(format!(
                "plans/{name}.scm, line {}:\n  golden: {w}\n  now:    {g}",
                k + 1
            ));
        }
    }
    assert!(
        problems.is_empty(),
        "the traces differ from tests/golden (SPATULA_BLESS=1 rewrites them if the change is meant):\n{}",
        problems.join("\n")
    );
}

/// `spatula bench --verdicts`: one JSON line per candidate, every predicate evaluated, in
/// the peer's format; a bad seed range is an error saying what is taken.
#[test]
fn bench_verdicts_prints_one_json_line_per_candidate_and_refuses_bad_seeds() {
    let out = spatula()
        .args(["bench", "--verdicts", "5..2"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("the range 5..2 is empty") && stderr.contains("A..B"),
        "{stderr}"
    );
    if common::data_dir().is_none() {
        return;
    }
    let out = spatula()
        .args(["bench", "--verdicts", "0", "--candidates", "3"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 3, "{stdout}");
    for (i, l) in lines.iter().enumerate() {
        for key in [
            "\"seed\": 0",
            &format!("\"i\": {i}"),
            "\"stable\": ",
            "\"d\": ",
            "\"a\": ",
            "\"visible\": ",
            "\"ratio\": ",
            "\"reachable\": ",
            "\"reach\": \"scene\"",
            "\"reachable_spatula\": ",
        ] {
            assert!(l.contains(key), "{key} missing: {l}");
        }
    }
    // Seed 0's first candidate is SCENE.md's first solution, on every predicate.
    assert!(
        lines[0].contains("\"stable\": true")
            && lines[0].contains("\"visible\": true")
            && lines[0].contains("\"reachable\": true"),
        "{}",
        lines[0]
    );
    // The agreement with the peer's file goes to standard error.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("agrees with the peer on"), "{stderr}");
}
