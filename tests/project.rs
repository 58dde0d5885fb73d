//! Contract: `spatula project` gives every world one outcome that depends on the world
//! alone: the same for any number of threads, the same when the worlds are projected in
//! four shards by four processes and merged, and the same again when `spatula run
//! --world-seed K` replays one. Bad arguments are clear errors.

use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const PLAN: &str = "tests/data/projection.scm";

fn spatula(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spatula"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .unwrap()
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("spatula-project-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The results file's lines without their times, in world order.
fn outcomes(path: &Path) -> Vec<serde_json::Value> {
    let mut v: Vec<serde_json::Value> = std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| {
            let mut x: serde_json::Value = serde_json::from_str(l).unwrap();
            x.as_object_mut().unwrap().remove("seconds");
            x
        })
        .collect();
    v.sort_by_key(|x| x["world"].as_u64());
    v
}

/// The summary without the lines that depend on time.
fn summary(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter(|l| !l.starts_with("slowest") && !l.contains(" s wall "))
        .collect::<Vec<_>>()
        .join("\n")
}

fn project(worlds: &str, extra: &[&str], out: &Path) -> Output {
    let out = out.to_str().unwrap();
    let mut args = vec!["project", PLAN, "--worlds", worlds, "--out", out];
    args.extend_from_slice(extra);
    let o = spatula(&args);
    assert!(o.status.success(), "{}", text(&o));
    o
}

#[test]
fn every_world_has_one_outcome_whatever_the_threads_and_shards() {
    let d = dir();
    let one = d.join("one.jsonl");
    let whole = project("12", &["--threads", "1"], &one);
    let two = d.join("two.jsonl");
    project("12", &["--threads", "2"], &two);
    let a = outcomes(&one);
    assert_eq!(a.len(), 12);
    assert_eq!(a, outcomes(&two));
    // The plan's worlds are of every kind.
    let kinds: std::collections::BTreeSet<&str> =
        a.iter().map(|x| x["outcome"].as_str().unwrap()).collect();
    assert_eq!(
        kinds.into_iter().collect::<Vec<_>>(),
        ["error", "failure", "invalid-world", "success"]
    );
    // Four processes, a slice each, then merged.
    let mut files = Vec::new();
    for k in 0..4 {
        let f = d.join(format!("shard-{k}.jsonl"));
        project("12", &["--shard", &format!("{k}/4"), "--threads", "1"], &f);
        files.push(f);
    }
    let mut args = vec!["project", "--merge"];
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    args.extend(names.iter().map(String::as_str));
    let merged = spatula(&args);
    assert!(merged.status.success(), "{}", text(&merged));
    // The summary of one process (its first line names the plan the same way).
    assert_eq!(summary(&merged), summary(&whole));
    let mut sharded: Vec<serde_json::Value> = files.iter().flat_map(|f| outcomes(f)).collect();
    sharded.sort_by_key(|x| x["world"].as_u64());
    assert_eq!(sharded, a);
    assert!(
        summary(&whole).contains("worlds succeeded")
            && summary(&whole).contains("replay one object-not-found"),
        "{}",
        summary(&whole)
    );
}

#[test]
fn the_plot_is_a_picture_and_the_results_say_what_was_drawn() {
    let d = dir();
    let f = d.join("plot.jsonl");
    let png = d.join("plot.png");
    project("6", &["--plot", png.to_str().unwrap()], &f);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // Every valid world says whether the bottle was there and where the cup started.
    for o in outcomes(&f) {
        if o["outcome"] == "invalid-world" {
            continue;
        }
        let names: Vec<&str> = o["varied"]
            .as_array()
            .unwrap()
            .iter()
            .map(|q| q[0].as_str().unwrap())
            .collect();
        assert!(
            names.contains(&"mondamin present") && names.contains(&"cup-1 dx"),
            "{o}"
        );
        assert_eq!(o["placed"][0][0], "cup-1", "{o}");
    }
}

#[test]
fn run_with_a_world_seed_replays_that_world() {
    let d = dir();
    let f = d.join("replay.jsonl");
    project("8", &[], &f);
    for o in outcomes(&f) {
        let seed = o["seed"].as_u64().unwrap().to_string();
        let run = spatula(&["run", PLAN, "--world-seed", &seed]);
        let said = text(&run);
        match o["outcome"].as_str().unwrap() {
            "success" => assert!(run.status.success(), "{said}"),
            _ => {
                assert!(!run.status.success(), "{said}");
                let message = o["message"].as_str().unwrap();
                assert!(said.contains(message), "{message} not in {said}");
            }
        }
    }
    // A plain run is the world as written: the bottle is there.
    let plain = spatula(&["run", PLAN]);
    assert!(text(&plain).contains("found mondamin"), "{}", text(&plain));
}

#[test]
fn bad_arguments_are_clear_errors() {
    let d = dir();
    let out = d.join("bad.jsonl");
    let o = out.to_str().unwrap();
    let said = |args: &[&str]| {
        let r = spatula(args);
        assert!(!r.status.success(), "{args:?} succeeded");
        text(&r)
    };
    assert!(said(&["project", PLAN, "--worlds", "0", "--out", o])
        .contains("--worlds must be 1 or more"));
    assert!(said(&["project", PLAN, "--shard", "4/4", "--out", o]).contains("--shard takes K/N"));
    assert!(said(&["project", PLAN, "--shard", "x", "--out", o]).contains("got \"x\""));
    assert!(said(&["project", "no/such/plan.scm", "--out", o]).contains("cannot read the plan"));
    assert!(said(&["project", "--merge", "no/such.jsonl"])
        .contains("cannot read the results file no/such.jsonl"));
    let garbled = d.join("garbled.jsonl");
    std::fs::write(&garbled, "{not json\n").unwrap();
    assert!(said(&["project", "--merge", garbled.to_str().unwrap()])
        .contains("garbled.jsonl:1: not JSON"));
    // Two runs with different seeds do not merge.
    let a = d.join("a.jsonl");
    let b = d.join("b.jsonl");
    project("2", &[], &a);
    project("2", &["--seed", "1"], &b);
    assert!(said(&[
        "project",
        "--merge",
        a.to_str().unwrap(),
        b.to_str().unwrap()
    ])
    .contains("of another run"));
    assert!(said(&[
        "project",
        "--merge",
        a.to_str().unwrap(),
        a.to_str().unwrap()
    ])
    .contains("world 0 is in"));
    assert!(said(&["run", PLAN, "--world-seed", "3", "--seed", "2"]).contains("leave out --seed"));
}

#[test]
fn vary_varies_only_with_a_world_seed_and_custom_variations_get_theirs() {
    let mut s = spatula::Session::new().unwrap();
    let cup_x = "(lambda (w) (car (car (pose w 'cup-1))))";
    s.eval(&format!("(define cup-x {cup_x}) (define (lift w seed) (assert-pose w 'mondamin (make-pose 1.0 0.2 (+ 1.0 (/ (modulo seed 100) 1000.0)))))"))
        .unwrap();
    let src =
        "(define v (vary (kitchen-world) (list '(pose-noise cup-1 0.05 0) (list 'custom lift))))
               (list (- (cup-x v) (cup-x (kitchen-world))) (caddr (car (pose v 'mondamin))))";
    let as_written = s.eval(src).unwrap().last().unwrap().to_string();
    assert!(
        as_written.starts_with("(0 ") || as_written.starts_with("(0.0 "),
        "{as_written}"
    );
    s.set_world_seed(Some(12));
    let a = s.eval(src).unwrap().last().unwrap().to_string();
    let b = s.eval(src).unwrap().last().unwrap().to_string();
    assert_eq!(a, b, "the same world seed, the same world");
    assert_ne!(a, as_written);
    s.set_world_seed(Some(13));
    assert_ne!(s.eval(src).unwrap().last().unwrap().to_string(), a);
    let e = s
        .eval("(vary (kitchen-world) (list (list 'custom (lambda (w seed) 42))))")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("the custom variation must return a world, got 42"),
        "{e}"
    );
}

/// Ctrl-C (SIGINT) while worlds are under way: the worlds under way are interrupted and
/// left out, the results and the summary hold the worlds done, and the exit status says
/// the run was interrupted. A third of this plan's worlds never end, so without the
/// interruption the run would not end either.
#[test]
fn ctrl_c_ends_the_run_with_the_summary_of_the_worlds_done() {
    let out = dir().join("interrupted.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_spatula"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "project",
            "tests/data/endless-projection.scm",
            "--worlds",
            "60",
            "--threads",
            "2",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The handler is in place once the run says what it projects.
    let mut first = String::new();
    std::io::BufReader::new(child.stderr.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("projecting 60 of 60 worlds"), "{first}");
    std::thread::sleep(Duration::from_secs(3));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let asked = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if asked.elapsed() > Duration::from_secs(60) {
            child.kill().unwrap();
            panic!("spatula project still running a minute after Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let mut stdout = String::new();
    std::io::Read::read_to_string(&mut child.stdout.take().unwrap(), &mut stdout).unwrap();
    assert_eq!(status.code(), Some(130), "{stdout}");
    let done = outcomes(&out);
    assert!(
        stdout.contains(&format!(
            "interrupted: {} of 60 worlds projected",
            done.len()
        )),
        "{stdout}"
    );
    assert!(done.len() < 60, "{stdout}");
    assert!(
        stdout.contains(&format!("{0} of {0} worlds succeeded", done.len())),
        "the summary of the worlds done: {stdout}"
    );
    for o in &done {
        assert_eq!(o["outcome"], "success", "{o}");
        assert_ne!(
            o["seed"].as_u64().unwrap() % 3,
            0,
            "a never-ending world in: {o}"
        );
    }
}

/// A plan that does not compile is each world's outcome (a Scheme error naming the file),
/// not the end of the run.
#[test]
fn a_plan_that_does_not_compile_is_each_worlds_error() {
    let d = dir();
    let plan = d.join("unbalanced.scm");
    std::fs::write(&plan, "(define x 1)\n(displayln (+ x 1)\n").unwrap();
    let out = d.join("unbalanced.jsonl");
    let r = spatula(&[
        "project",
        plan.to_str().unwrap(),
        "--worlds",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", text(&r));
    let done = outcomes(&out);
    assert_eq!(done.len(), 3);
    for o in &done {
        assert_eq!(o["outcome"], "error", "{o}");
        assert_eq!(o["kind"], "scheme-error", "{o}");
    }
    assert!(text(&r).contains("0 of 3 worlds succeeded"), "{}", text(&r));
}

#[test]
fn a_sandboxed_projection_refuses_the_machine_in_every_world_and_replays_sandboxed() {
    let d = dir();
    let plan = d.join("reaching-out.scm");
    // Half the worlds (by their seed's parity) reach for the environment.
    std::fs::write(
        &plan,
        "(if (even? (world-seed)) (env-var \"HOME\") (displayln (stable? (kitchen-world) 'cup-1)))\n",
    )
    .unwrap();
    let out = d.join("reaching-out.jsonl");
    let r = spatula(&[
        "project",
        plan.to_str().unwrap(),
        "--worlds",
        "6",
        "--sandbox",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", text(&r));
    let done = outcomes(&out);
    assert_eq!(done.len(), 6);
    let refused = done.iter().filter(|o| o["kind"] == "scheme-error").count();
    assert!(refused > 0 && refused < 6, "{done:?}");
    for o in done.iter().filter(|o| o["kind"] == "scheme-error") {
        let m = o["message"].as_str().unwrap();
        assert!(
            m.contains("env-var is not available in a sandboxed session"),
            "{m}"
        );
    }
    assert!(
        text(&r).contains(": spatula run --sandbox "),
        "the replay line runs the plan sandboxed too: {}",
        text(&r)
    );
    // The same plan unsandboxed: every world succeeds.
    let r = spatula(&[
        "project",
        plan.to_str().unwrap(),
        "--worlds",
        "6",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(text(&r).contains("6 of 6 worlds succeeded"), "{}", text(&r));
}
