//! Benchmarks of robots: loading the real PR2, forward kinematics, IK (spatula's damped
//! least squares against the `k` crate's Jacobian solver on the same targets), reachable?
//! and blocking on the benchmark scene. Needs `../shared/data/pycram` (or
//! `$SPATULA_DATA_DIR/pycram`); prints why and skips the real-data groups without it.
//! Results with date and machine are in BENCHMARKS.md.
//!
//! Run: `cargo bench --bench robot` (with `--features compare-k`, also the k crate's
//! solver on the same IK targets).

use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use spatula::bench_scene;
use spatula::geometry::Pose;
use spatula::predicates::{blocking, reachable, BlockingParams, ReachParams};
use spatula::robot::{load_urdf, solve_ik, Chain, IkParams, Model, UrdfOptions};

fn data_dir() -> Option<std::path::PathBuf> {
    let d = bench_scene::data_dir();
    if d.is_none() {
        eprintln!("skipping the real-data benchmarks: no real data (set SPATULA_DATA_DIR)");
    }
    d
}

fn bench_state(m: &Model) -> Vec<f64> {
    bench_scene::robot_state(m).unwrap()
}

/// `n` reachable tool targets of the right arm, in the torso frame: forward kinematics of
/// random joint values within the limits (seeded).
fn targets(m: &Model, chain: &Chain, n: usize) -> Vec<(Vec<f64>, Pose)> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
    let state = bench_state(m);
    (0..n)
        .map(|_| {
            let q: Vec<f64> = chain
                .limits(m)
                .iter()
                .map(|l| match l {
                    Some((lo, hi)) => rng.random_range(*lo..=*hi),
                    None => rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                })
                .collect();
            let p = chain.tip_pose(m, &Pose::identity(), &q, &state);
            (q, p)
        })
        .collect()
}

fn robot(c: &mut Criterion) {
    let Some(dir) = data_dir() else { return };
    let urdf = dir.join("resources/robots/pr2.urdf");
    let uncached = UrdfOptions {
        cache: false,
        ..UrdfOptions::default()
    };
    let mut g = c.benchmark_group("pr2");
    g.sample_size(20);
    g.bench_function("load the real PR2 with meshes (no cache)", |b| {
        b.iter(|| load_urdf(&urdf, &uncached).unwrap())
    });
    g.finish();
    let m = load_urdf(&urdf, &UrdfOptions::default()).unwrap();
    let state = bench_state(&m);
    c.bench_function("forward kinematics, all 88 links", |b| {
        b.iter(|| m.link_poses(&state))
    });
    let chain = Chain::new(
        &m,
        m.link("torso_lift_link").unwrap(),
        m.link("r_gripper_tool_frame").unwrap(),
    )
    .unwrap();
    let start: Vec<f64> = chain.joints.iter().map(|&k| state[k]).collect();
    c.bench_function("forward kinematics, right arm tool frame", |b| {
        b.iter(|| chain.tip_pose(&m, &Pose::identity(), &start, &state))
    });

    // IK: the same 100 reachable targets for both solvers, from the park configuration.
    let goals = targets(&m, &chain, 100);
    let params = IkParams::default();
    let ours =
        |p: &Pose| solve_ik(&m, &chain, &Pose::identity(), p, &state, &start, &params).unwrap();
    let ours_ok = goals.iter().filter(|(_, p)| ours(p).success).count();
    let single = IkParams {
        restarts: 0,
        ..params
    };
    let ours_single_ok = goals
        .iter()
        .filter(|(_, p)| {
            solve_ik(&m, &chain, &Pose::identity(), p, &state, &start, &single)
                .unwrap()
                .success
        })
        .count();

    println!(
        "IK success on 100 random reachable right-arm targets from park: spatula {ours_ok}% \
         ({ours_single_ok}% without restarts)"
    );
    let mut i = 0;
    c.bench_function("ik: spatula DLS, random reachable targets", |b| {
        b.iter(|| {
            i = (i + 1) % goals.len();
            ours(&goals[i].1)
        })
    });
    #[cfg(feature = "compare-k")]
    k_solver(c, &urdf, &m, &state, &start, &goals, &params);
    // A target in reach of the shoulder that no configuration attains: behind the robot.
    let behind = Pose::from_xyz(-0.45, -0.19, 0.0);
    c.bench_function("ik: spatula DLS, failure (behind the shoulder)", |b| {
        b.iter(|| assert!(!ours(&behind).success))
    });

    // The benchmark scene of SCENE.md with the cup at GOOD and at FAR.
    let w = bench_scene::bench_world(&dir).unwrap();
    let far = w
        .move_object(
            "cup",
            Pose::from_xyz(
                bench_scene::FAR[0],
                bench_scene::FAR[1],
                bench_scene::FAR[2],
            ),
        )
        .unwrap();
    let rp = ReachParams::default();
    c.bench_function("reachable? cup at GOOD (reachable, early exit)", |b| {
        b.iter(|| assert!(reachable(&w, "pr2", "cup", None, &rp).unwrap()))
    });
    c.bench_function("reachable? cup at FAR (both arms, both grasps fail)", |b| {
        b.iter(|| assert!(!reachable(&far, "pr2", "cup", None, &rp).unwrap()))
    });
    let bp = BlockingParams::default();
    c.bench_function(
        "blocking cup at GOOD (4 solutions per arm and grasp)",
        |b| b.iter(|| blocking(&w, "pr2", "cup", &bp).unwrap()),
    );
}

/// The k crate's Jacobian solver on the same targets (`--features compare-k`).
#[cfg(feature = "compare-k")]
fn k_solver(
    c: &mut Criterion,
    urdf: &std::path::Path,
    m: &Model,
    state: &[f64],
    start: &[f64],
    goals: &[(Vec<f64>, Pose)],
    params: &IkParams,
) {
    let kchain = k::Chain::<f64>::from_urdf_file(urdf).unwrap();
    let arm = k::SerialChain::from_end_to_root(
        kchain.find("r_gripper_tool_joint").unwrap(),
        kchain.find("r_shoulder_pan_joint").unwrap(),
    );
    let solver = k::JacobianIkSolver::new(
        params.position_tolerance,
        params.orientation_tolerance,
        0.5,
        100,
    );
    let k_start: Vec<f64> = start.to_vec();
    // k works in the robot's root frame, from the world transforms of the whole tree.
    kchain.update_transforms();
    let torso = m.link_poses(state)[m.link("torso_lift_link").unwrap()];
    let theirs = |p: &Pose| {
        arm.set_joint_positions_clamped(&k_start);
        let world_target = torso.compose(p);
        let iso = world_target.isometry();
        let target = k::Isometry3::from_parts(
            k::Translation3::new(iso.translation.x, iso.translation.y, iso.translation.z),
            k::UnitQuaternion::from_quaternion(k::nalgebra::Quaternion::new(
                iso.rotation.w,
                iso.rotation.i,
                iso.rotation.j,
                iso.rotation.k,
            )),
        );
        k::InverseKinematicsSolver::solve(&solver, &arm, &target).is_ok()
    };
    let k_ok = goals.iter().filter(|(_, p)| theirs(p)).count();
    println!("IK success on the same targets: k {k_ok}%");
    let mut i = 0;
    c.bench_function("ik: k JacobianIkSolver, same targets", |b| {
        b.iter(|| {
            i = (i + 1) % goals.len();
            theirs(&goals[i].1)
        })
    });
}

criterion_group!(benches, robot);
criterion_main!(benches);
