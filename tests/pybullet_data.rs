//! Contract: the URDFs PyBullet users load first (`../shared/data/pybullet_data`, written by
//! people outside this project) load, each with the warnings of `tests/golden/pybullet-loading.txt`;
//! forward kinematics of the Panda, the xArm and the iiwa agrees with PyBullet's
//! (`tests/data/reference/fk.txt`, made once by `fk_reference.py` beside it); the Panda and the
//! xArm reach what lies within their arms and not what lies beyond, their hands the right way
//! round. `SPATULA_BLESS=1` rewrites the loading snapshot.

mod common;

use std::path::Path;

use common::pybullet_dir;
use spatula::predicates::{grasps_of, reach_attempts, reachable, ReachParams};
use spatula::robot::{check_urdfs, load_urdf, urdf_files, GraspKind, Outcome, UrdfOptions};
use spatula::world::{Articulation, ObjectOptions, Pose, World};

fn snapshot(dir: &Path) -> String {
    let files = urdf_files(dir).unwrap();
    let mut out = String::new();
    for c in check_urdfs(&files, &UrdfOptions::default()) {
        let rel = c.path.strip_prefix(dir).unwrap().display().to_string();
        match c.outcome {
            Outcome::Loaded(w) if w.is_empty() => out.push_str(&format!("ok {rel}\n")),
            Outcome::Loaded(w) => {
                out.push_str(&format!("warn {rel}\n"));
                for x in w {
                    out.push_str(&format!("  {x}\n"));
                }
            }
            Outcome::Refused(e) => out.push_str(&format!("error {rel}: {e}\n")),
        }
    }
    out
}

#[test]
fn every_urdf_loads_with_the_warnings_of_the_snapshot() {
    let Some(dir) = pybullet_dir() else { return };
    let got = snapshot(&dir);
    let loaded = got
        .lines()
        .filter(|l| l.starts_with("ok ") || l.starts_with("warn "))
        .count();
    let refused: Vec<&str> = got.lines().filter(|l| l.starts_with("error ")).collect();
    assert!(refused.is_empty(), "refused: {refused:#?}");
    assert_eq!(loaded, 56, "{got}");
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/pybullet-loading.txt");
    if std::env::var("SPATULA_BLESS").is_ok_and(|v| v == "1") {
        std::fs::write(&golden, &got).unwrap();
    }
    let want = std::fs::read_to_string(&golden).unwrap_or_default();
    assert_eq!(
        got, want,
        "the loading table changed; SPATULA_BLESS=1 rewrites it"
    );
}

/// `fk.txt`: (robot file, [(joint values, link poses)]).
type Reference = Vec<(String, Vec<(Vec<(String, f64)>, Vec<(String, Pose)>)>)>;

fn reference() -> Reference {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference/fk.txt"
    ))
    .unwrap();
    let mut out: Reference = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let w: Vec<&str> = line.split_whitespace().collect();
        let num = |k: usize| w[k].parse::<f64>().unwrap();
        match w[0] {
            "robot" => out.push((w[1].to_string(), Vec::new())),
            "state" => out.last_mut().unwrap().1.push((Vec::new(), Vec::new())),
            "joint" => {
                let s = out.last_mut().unwrap().1.last_mut().unwrap();
                s.0.push((w[1].to_string(), num(2)));
            }
            "link" => {
                let s = out.last_mut().unwrap().1.last_mut().unwrap();
                let p = Pose::try_new([num(2), num(3), num(4)], [num(5), num(6), num(7), num(8)]);
                s.1.push((w[1].to_string(), p.unwrap()));
            }
            other => panic!("fk.txt: unknown line kind {other}"),
        }
    }
    out
}

#[test]
fn forward_kinematics_agrees_with_pybullet() {
    let Some(dir) = pybullet_dir() else { return };
    let shared = dir.parent().unwrap();
    let robots = reference();
    assert_eq!(robots.len(), 3);
    let mut checked = 0;
    for (file, states) in robots {
        let m = load_urdf(&shared.join(&file), &UrdfOptions::default()).unwrap();
        assert_eq!(states.len(), 5, "{file}");
        for (joints, links) in states {
            let mut s = m.zero_state();
            let mut followers = Vec::new();
            for (name, v) in &joints {
                let k = m.joint(name).unwrap();
                if m.joints()[k].mimic.is_some() {
                    followers.push((k, *v));
                } else {
                    s[k] = *v;
                }
            }
            m.resolve_mimics(&mut s);
            // spatula computes the mimic joints from their masters as the script did.
            for (k, v) in followers {
                assert!((s[k] - v).abs() < 1e-12, "{file}: {}", m.joints()[k].name);
            }
            let poses = m.link_poses(&s);
            assert_eq!(
                links.len(),
                m.links().len(),
                "{file}: every link is in the reference"
            );
            for (name, want) in links {
                let got = poses[m.link(&name).unwrap()];
                assert!(
                    got.distance(&want) < 2e-5,
                    "{file} {name}: {:?} vs {:?}",
                    got.xyz(),
                    want.xyz()
                );
                assert!(
                    got.angle_to(&want) < 2e-5,
                    "{file} {name}: {} rad",
                    got.angle_to(&want)
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 5 * (13 + 15 + 8));
}

/// `robot` (a pybullet_data URDF) at the origin and a 6 cm cube-ish block at `at` on the floor.
fn arm_and_block(dir: &Path, file: &str, at: [f64; 3]) -> World {
    let m = load_urdf(&dir.join(file), &UrdfOptions::default()).unwrap();
    let robot = Articulation::new(m).parked().unwrap();
    World::new()
        .assert_articulated("robot", robot, Pose::identity())
        .unwrap()
        .assert_object(
            "box",
            "block",
            Pose::from_xyz(at[0], at[1], at[2]),
            &ObjectOptions::default(),
        )
        .unwrap()
}

#[test]
fn the_panda_and_the_xarm_reach_within_their_arms_hand_first() {
    let Some(dir) = pybullet_dir() else { return };
    let params = ReachParams::default();
    for file in ["franka_panda/panda.urdf", "xarm/xarm6_with_gripper.urdf"] {
        let near = arm_and_block(&dir, file, [0.45, 0.1, 0.0]);
        assert!(
            reachable(&near, "robot", "block", None, &params).unwrap(),
            "{file}"
        );
        let far = arm_and_block(&dir, file, [1.6, 0.0, 0.0]);
        assert!(
            !reachable(&far, "robot", "block", None, &params).unwrap(),
            "{file}"
        );
        // The solution puts the tool centre point at the grasp pose, the hand's approach
        // axis along the grasp's direction (down, for the top grasp).
        let attempts = reach_attempts(&near, "robot", "block", None, &params, true).unwrap();
        let hit = attempts.last().unwrap();
        assert!(hit.result.success, "{file}");
        let o = near.object("robot").unwrap();
        let art = o.articulation().unwrap();
        let arm = &art.arms()[0];
        let grasps = grasps_of(&near, "robot", "block", arm, &params.grasp).unwrap();
        let (_, grasp, _) = grasps.iter().find(|g| Some(g.0) == hit.grasp).unwrap();
        let mut s = art.state().to_vec();
        for (k, &j) in hit.joints.iter().enumerate() {
            s[j] = hit.result.q[k];
        }
        art.model().resolve_mimics(&mut s);
        let tcp = o
            .pose()
            .compose(&art.model().link_poses(&s)[arm.tool])
            .compose(&arm.tcp);
        assert!(
            tcp.distance(grasp) < 2.0 * params.ik.position_tolerance,
            "{file}"
        );
        assert!(
            tcp.angle_to(grasp) < 2.0 * params.ik.orientation_tolerance,
            "{file}"
        );
        if hit.grasp == Some(GraspKind::Top) {
            let approach = tcp.isometry().rotation * nalgebra::Vector3::from(arm.approach);
            assert!(approach.z < -0.99, "{file}: the hand points {approach:?}");
        }
    }
}

#[test]
fn the_trays_wall_blocks_a_grasp_of_what_stands_right_behind_it() {
    let Some(dir) = pybullet_dir() else { return };
    let load = |f: &str| load_urdf(&dir.join(f), &UrdfOptions::default()).unwrap();
    let panda = Articulation::new(load("franka_panda/panda.urdf"))
        .parked()
        .unwrap();
    let table = Articulation::new(load("table/table.urdf"));
    let tray = Articulation::new(load("tray/traybox.urdf"));
    let lego = load("lego/lego.urdf");
    assert!(lego.moves_as_object());
    let scene = World::new()
        .assert_articulated("table", table, Pose::identity())
        .unwrap()
        .assert_articulated("panda", panda, Pose::from_xyz(-0.6, 0.0, 0.625))
        .unwrap()
        .assert_articulated("tray", tray, Pose::from_xyz(-0.15, 0.3, 0.625))
        .unwrap();
    let with_lego = |x: f64, y: f64| {
        let o = spatula::world::Object::from_model(
            "lego",
            "lego",
            lego.clone(),
            Pose::from_xyz(x, y, 0.6411),
            None,
            spatula::world::Motion::Dynamic,
        )
        .unwrap();
        scene.insert(o).unwrap()
    };
    let params = spatula::predicates::BlockingParams {
        reach: ReachParams::default(),
        solutions: 3,
        contact: Default::default(),
    };
    // 2 cm outside the tray's -y wall: the open hand would hit the wall.
    let behind = with_lego(-0.2, -0.02);
    assert!(reachable(&behind, "panda", "lego", None, &params.reach).unwrap());
    let hit = spatula::predicates::blocking(&behind, "panda", "lego", &params).unwrap();
    assert_eq!(hit, vec!["tray".to_string()]);
    // Clear of it, nothing blocks; the table it stands on never does.
    let clear = with_lego(0.05, -0.35);
    let none = spatula::predicates::blocking(&clear, "panda", "lego", &params).unwrap();
    assert!(none.is_empty(), "{none:?}");
}

#[test]
fn the_suggestion_finds_each_arm_its_hand_and_which_way_its_gripper_closes() {
    let Some(dir) = pybullet_dir() else { return };
    let suggest = |f: &str| {
        let m = load_urdf(&dir.join(f), &UrdfOptions::default()).unwrap();
        let d = spatula::robot::description::suggest(&m);
        (m, d)
    };
    // The xArm's gripper drive closes towards its upper limit (0 is open): the fingers come
    // together at 0.85, which the suggestion measures rather than assumes.
    let (m, d) = suggest("xarm/xarm6_with_gripper.urdf");
    assert_eq!(d.base, spatula::robot::Base::Fixed);
    let arm = &d.arms[0];
    assert_eq!(m.links()[arm.tool].name, "link6");
    assert_eq!(arm.approach, [0.0, 0.0, 1.0]);
    let g = arm.gripper[0];
    assert_eq!(
        (m.joints()[g.joint].name.as_str(), g.open, g.closed),
        ("drive_joint", 0.0, 0.85)
    );
    // The Panda's fingers open towards their upper limit.
    let (m, d) = suggest("franka_panda/panda.urdf");
    let g = d.arms[0].gripper[0];
    assert_eq!(
        (m.joints()[g.joint].name.as_str(), g.open, g.closed),
        ("panda_finger_joint1", 0.04, 0.0)
    );
    assert_eq!(
        (d.arms[0].approach, d.arms[0].up),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    );
    // The iiwa's flange points along its last joint; no gripper, no camera.
    let (m, d) = suggest("kuka_iiwa/model.urdf");
    assert_eq!(m.links()[d.arms[0].tool].name, "lbr_iiwa_link_7");
    assert_eq!(d.arms[0].approach, [0.0, 0.0, 1.0]);
    assert!(d.arms[0].gripper.is_empty() && d.camera.is_none());
    // Wheels make a base mobile; a lone gripper has no arm.
    assert_eq!(
        suggest("husky/husky.urdf").1.base,
        spatula::robot::Base::Mobile
    );
    assert!(suggest("pr2_gripper.urdf").1.arms.is_empty());
}
