//! Contract: robots in worlds. spatula's own PR2-like robot loads and finds its arms; joint
//! states are part of the world value and are checked against the limits; reachable says
//! yes in front of the robot and no far from it or behind it; blocking names an obstacle
//! right in front of a target and nothing once it is gone; nothing changes the world.

use spatula::physics::ContactParams;
use spatula::predicates::{
    blocking, contacts, reach_pose, reachable, reachable_arms, BlockingParams, ReachParams,
};
use spatula::robot::{parse_urdf, spatula_pr2, UrdfOptions};
use spatula::world::{
    kitchen_world, Articulation, Geometry, ObjectOptions, Pose, Shape, World, WorldError,
};

/// The robot alone at the origin, arms parked, with a table in front of it.
fn robot_and_table() -> World {
    let robot = Articulation::new(spatula_pr2()).parked().unwrap();
    World::new()
        .assert_articulated("pr2", robot, Pose::identity())
        .unwrap()
        .assert_object(
            "table",
            "table",
            Pose::from_xyz(0.95, 0.0, 0.0),
            &ObjectOptions::default(),
        )
        .unwrap()
}

fn with_cup(w: &World, x: f64, y: f64) -> World {
    w.assert_object(
        "cup",
        "cup",
        Pose::from_xyz(x, y, 0.75),
        &ObjectOptions::default(),
    )
    .unwrap()
}

#[test]
fn the_robot_has_two_seven_joint_arms_and_a_camera() {
    let m = spatula_pr2();
    let a = Articulation::new(m.clone());
    let names: Vec<&str> = a.arms().iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, vec!["left", "right"]);
    for arm in a.arms() {
        assert_eq!(arm.joints.len(), 7);
        assert_eq!(m.links()[arm.base].name, "torso_lift_link");
    }
    assert!(m.link("wide_stereo_optical_frame").is_ok());
    assert!(m.link("r_gripper_tool_frame").is_ok());
}

#[test]
fn joint_states_are_part_of_the_world_value_and_checked() {
    let w = robot_and_table();
    let before = w.snapshot();
    let up = w
        .update_articulation("pr2", |a| a.with_joints(&[("torso_lift_joint", 0.3)]))
        .unwrap();
    assert_eq!(w.snapshot(), before);
    let z = |w: &World| {
        let o = w.object("pr2").unwrap();
        let l = o
            .articulation()
            .unwrap()
            .model()
            .link("torso_lift_link")
            .unwrap();
        o.link_pose(l).unwrap().xyz()[2]
    };
    assert!((z(&up) - z(&w) - 0.3).abs() < 1e-12);
    let e = w
        .update_articulation("pr2", |a| a.with_joints(&[("torso_lift_joint", 0.5)]))
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "joint `torso_lift_joint` value 0.5 is outside its limits [0, 0.33]"
    );
    let e = w
        .update_articulation("pr2", |a| a.with_joints(&[("elbow", 0.0)]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("no movable joint `elbow`"), "{e}");
    assert!(matches!(
        w.update_articulation("table", |a| Ok(a.clone())),
        Err(WorldError::NotArticulated { .. })
    ));
    assert_eq!(w.snapshot(), before);
}

#[test]
fn mimic_fingers_follow_their_master() {
    let w = robot_and_table();
    let open = w
        .update_articulation("pr2", |a| {
            a.with_joints(&[("r_gripper_l_finger_joint", 0.4)])
        })
        .unwrap();
    let a = open.object("pr2").unwrap().articulation().unwrap().clone();
    let m = a.model();
    for j in [
        "r_gripper_r_finger_joint",
        "r_gripper_l_finger_tip_joint",
        "r_gripper_r_finger_tip_joint",
    ] {
        let k = m.joints().iter().position(|x| x.name == j).unwrap();
        assert!((a.state()[k] - 0.4).abs() < 1e-12, "{j}");
    }
}

#[test]
fn reachable_in_front_not_far_away_nor_behind() {
    let w = robot_and_table();
    let p = ReachParams::default();
    // The shoulders are at x = -0.05, z = 0.79; the cup's middle at z = 0.80.
    let near = with_cup(&w, 0.65, -0.15);
    assert!(reachable(&near, "pr2", "cup", None, &p).unwrap());
    assert!(reachable_arms(&near, "pr2", "cup", &p)
        .unwrap()
        .contains(&"right".to_string()));
    let far = with_cup(&w, 1.3, 0.0);
    assert!(!reachable(&far, "pr2", "cup", None, &p).unwrap());
    let behind = w
        .assert_object(
            "cup",
            "cup",
            Pose::from_xyz(-0.9, 0.0, 0.75),
            &ObjectOptions::default(),
        )
        .unwrap();
    assert!(!reachable(&behind, "pr2", "cup", None, &p).unwrap());
}

#[test]
fn reach_pose_reaches_the_pose_it_was_given() {
    let w = robot_and_table();
    let target = Pose::from_xyz(0.6, -0.2, 0.9);
    let at = reach_pose(&w, "pr2", "right", &target, &ReachParams::default()).unwrap();
    assert!(at.result.success, "{:?}", at.result);
    // Put the joints there and read the tool frame back by forward kinematics.
    let values: Vec<(String, f64)> = {
        let a = w.object("pr2").unwrap().articulation().unwrap().clone();
        at.joints
            .iter()
            .zip(&at.result.q)
            .map(|(&k, &v)| (a.model().joints()[k].name.clone(), v))
            .collect()
    };
    let set: Vec<(&str, f64)> = values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let moved = w
        .update_articulation("pr2", |a| a.with_joints(&set))
        .unwrap();
    let o = moved.object("pr2").unwrap();
    let tool = o
        .articulation()
        .unwrap()
        .model()
        .link("r_gripper_tool_frame")
        .unwrap();
    let reached = o.link_pose(tool).unwrap();
    assert!(
        reached.distance(&target) < 0.005 && reached.angle_to(&target) < 0.05,
        "{reached}"
    );
}

#[test]
fn an_obstacle_in_front_of_the_target_blocks_it() {
    let w = with_cup(&robot_and_table(), 0.65, -0.15);
    let params = BlockingParams::default();
    assert!(blocking(&w, "pr2", "cup", &params).unwrap().is_empty());
    let wall = Shape::at(
        Geometry::Box {
            size: [0.03, 0.4, 0.3],
        },
        Pose::from_xyz(0.0, 0.0, 0.15),
    )
    .unwrap();
    let blocked = w
        .assert_object(
            "box",
            "wall",
            Pose::from_xyz(0.56, -0.15, 0.75),
            &ObjectOptions {
                shapes: Some(vec![wall]),
                fixed: Some(true),
                ..Default::default()
            },
        )
        .unwrap();
    assert_eq!(
        blocking(&blocked, "pr2", "cup", &params).unwrap(),
        vec!["wall"]
    );
}

#[test]
fn links_are_named_like_objects() {
    let k = kitchen_world();
    let c = ContactParams::default();
    assert_eq!(contacts(&k, "base_link", &c).unwrap(), vec!["floor"]);
    assert_eq!(contacts(&k, "pr2/base_link", &c).unwrap(), vec!["floor"]);
    assert!(contacts(&k, "floor", &c)
        .unwrap()
        .contains(&"base_link".to_string()));
    let e = k.resolve("pr2/elbow").unwrap_err().to_string();
    assert!(e.contains("no link `elbow`"), "{e}");
    let e = k
        .move_object("base_link", Pose::identity())
        .unwrap_err()
        .to_string();
    assert!(e.contains("links move with their joints"), "{e}");
}

#[test]
fn the_default_kitchen_robot_reaches_the_cup_on_the_counter() {
    let k = kitchen_world();
    assert!(reachable(&k, "pr2", "cup-1", None, &ReachParams::default()).unwrap());
    assert!(!reachable(&k, "pr2", "plate-1", None, &ReachParams::default()).unwrap());
}

#[test]
fn a_bad_urdf_changes_no_world() {
    let w = robot_and_table();
    let before = w.snapshot();
    let e = parse_urdf(
        "<robot name='x'><link name='a'/><link name='b'/></robot>",
        None,
        "x",
        &UrdfOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("2 roots"), "{e}");
    assert_eq!(before, w.snapshot());
}
