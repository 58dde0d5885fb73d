//! Contract: pictures look as they did. A fixed scene rendered small (96 x 72) by the CPU
//! backend must match the golden images in `tests/golden/` within a perceptual tolerance
//! (mean channel difference and share of clearly different pixels); the GPU backend, where
//! an adapter exists, must match the same goldens a little more loosely. On failure the
//! test writes `<name>-actual.png` and `<name>-difference.png` to `target/golden/`.
//! `SPATULA_BLESS=1 cargo test --test pictures` rewrites the goldens.

use std::path::{Path, PathBuf};

use spatula::render::{ids_png, scene_png, Backend, Camera, Intrinsics};
use spatula::world::{ObjectOptions, Pose, World};

fn scene() -> World {
    let put = |w: World, t: &str, n: &str, p: Pose| {
        w.assert_object(t, n, p, &ObjectOptions::default()).unwrap()
    };
    let w = put(World::new(), "floor", "floor", Pose::identity());
    let w = put(w, "table", "table", Pose::identity());
    let w = put(w, "plate", "plate", Pose::from_xyz(0.0, 0.1, 0.75));
    let w = put(w, "mug", "mug", Pose::from_xyz(0.0, 0.1, 0.77));
    let w = put(w, "bottle", "bottle", Pose::from_xyz(0.15, -0.25, 0.75));
    put(w, "box", "box", Pose::from_xyz_yaw(-0.2, -0.3, 0.75, 0.4))
}

fn camera() -> Camera {
    Camera::new(
        Pose::from_xyz(1.1, 0.0, 1.3),
        Intrinsics {
            width: 96,
            height: 72,
            ..Intrinsics::default()
        },
    )
    .unwrap()
    .looking_at([0.0, -0.05, 0.8])
}

fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// Compares `actual` with the golden `name`; `mean` is the largest mean channel difference
/// allowed (0-255), `share` the largest share of pixels differing by more than 64.
fn compare(actual: &Path, name: &str, mean: f64, share: f64) {
    let golden = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var("SPATULA_BLESS").is_ok_and(|v| v == "1") {
        std::fs::copy(actual, &golden).unwrap();
        return;
    }
    let (w, h, a) = read_png(actual);
    let (gw, gh, g) = read_png(&golden);
    assert_eq!((w, h), (gw, gh), "{name}: size differs from the golden");
    let mut diff = Vec::with_capacity(a.len());
    let mut total = 0u64;
    let mut bad = 0usize;
    for (pa, pg) in a.chunks(3).zip(g.chunks(3)) {
        let d: Vec<u8> = pa.iter().zip(pg).map(|(x, y)| x.abs_diff(*y)).collect();
        total += d.iter().map(|&x| x as u64).sum::<u64>();
        if d.iter().any(|&x| x > 64) {
            bad += 1;
        }
        diff.extend(d.iter().map(|&x| 255 - x.saturating_mul(3)));
    }
    let m = total as f64 / a.len() as f64;
    let s = bad as f64 / (w * h) as f64;
    if m > mean || s > share {
        let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/golden");
        std::fs::create_dir_all(&out).unwrap();
        let stem = name.trim_end_matches(".png");
        std::fs::copy(actual, out.join(format!("{stem}-actual.png"))).unwrap();
        spatula::render::write_png(&out.join(format!("{stem}-difference.png")), w, h, &diff)
            .unwrap();
        panic!(
            "{name}: mean difference {m:.2} (allowed {mean}), {:.2} % of pixels clearly different (allowed {:.2} %); see {}",
            100.0 * s,
            100.0 * share,
            out.display()
        );
    }
}

fn render(backend: Backend, tag: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("spatula-pictures-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (s, i) = (dir.join("scene.png"), dir.join("ids.png"));
    scene_png(&scene(), &camera(), &s, backend).unwrap();
    let legend = ids_png(&scene(), &camera(), &i, backend).unwrap();
    let names: Vec<&str> = legend.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        vec!["floor", "table", "plate", "mug", "bottle", "box"]
    );
    (s, i)
}

#[test]
fn cpu_pictures_match_the_goldens() {
    let (s, i) = render(Backend::Cpu, "cpu");
    compare(&s, "scene-cpu.png", 1.5, 0.01);
    compare(&i, "ids-cpu.png", 1.5, 0.01);
}

#[test]
fn gpu_pictures_match_the_same_goldens() {
    if spatula::render::id_image(&World::new(), &camera(), None, Backend::Gpu).is_err() {
        eprintln!(
            "skipped: no wgpu adapter ({})",
            spatula::render::gpu_status()
        );
        return;
    }
    if std::env::var("SPATULA_BLESS").is_ok_and(|v| v == "1") {
        return;
    }
    let (s, i) = render(Backend::Gpu, "gpu");
    compare(&s, "scene-cpu.png", 4.0, 0.03);
    compare(&i, "ids-cpu.png", 4.0, 0.03);
}

#[test]
fn the_render_command_draws_what_a_scene_file_builds_and_asks() {
    // The robot's view, the view from above, the ID image and one costmap per designator
    // the file resolves: each as it looked when blessed (CPU backend, seed 0).
    let out = std::env::temp_dir().join(format!("spatula-render-cmd-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/plans/breakfast-scene.scm");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_spatula"))
        .args(["render", scene, "--out"])
        .arg(&out)
        .env("SPATULA_RENDER_BACKEND", "cpu")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let files = [
        "scene-robot.png",
        "scene-above.png",
        "scene-ids.png",
        "costmap-1.png",
        "costmap-2.png",
    ];
    for f in files {
        assert!(stdout.contains(f), "{f} not reported:\n{stdout}");
        compare(&out.join(f), &format!("render-{f}"), 1.5, 0.01);
    }
    assert!(
        stdout.contains("the costmap of (a location ((on counter) (for cup-1)"),
        "{stdout}"
    );
    assert!(
        !out.join("costmap-3.png").exists(),
        "two designators, two costmaps"
    );
}
