//! Contract: no function or relation ever changes a world it was given. Random worlds and
//! random sequences of operations, through the Rust API and through Scheme; the world's
//! serialized snapshot must be byte-identical before and after.

use proptest::prelude::*;
use spatula::costmap::{PoseOnOptions, PoseOnSampler};
use spatula::physics::{ContactParams, StabilityParams};
use spatula::predicates;
use spatula::world::{ObjectOptions, Pose, World};
use spatula::Session;

const TYPES: &[&str] = &[
    "mug", "cup", "plate", "bowl", "bottle", "box", "tray", "pot",
];

/// A table with up to six objects on it or above it.
fn world_strategy() -> impl Strategy<Value = World> {
    prop::collection::vec(
        (
            0..TYPES.len(),
            -0.35f64..0.35,
            -0.5f64..0.5,
            0.0f64..0.1,
            -3.2f64..3.2,
        ),
        0..6,
    )
    .prop_map(|items| {
        let mut w = World::new()
            .assert_object(
                "table",
                "table",
                Pose::identity(),
                &ObjectOptions::default(),
            )
            .unwrap();
        for (k, (t, x, y, dz, yaw)) in items.into_iter().enumerate() {
            let name = format!("{}-{k}", TYPES[t]);
            let pose = Pose::from_xyz_yaw(x, y, 0.75 + dz, yaw);
            w = w
                .assert_object(TYPES[t], &name, pose, &ObjectOptions::default())
                .unwrap();
        }
        w
    })
}

#[derive(Clone, Debug)]
enum Op {
    Move(usize, f64, f64),
    Retract(usize),
    Assert(usize),
    Contact(usize, usize),
    Contacts(usize),
    Pairs,
    Stable(usize),
    StableObjects,
    WorldStable,
    Sample(usize, u64),
    Similar,
}

fn op_strategy() -> impl Strategy<Value = Op> {
    prop_oneof![
        (0usize..8, -0.3f64..0.3, -0.3f64..0.3).prop_map(|(i, x, y)| Op::Move(i, x, y)),
        (0usize..8).prop_map(Op::Retract),
        (0usize..TYPES.len()).prop_map(Op::Assert),
        (0usize..8, 0usize..8).prop_map(|(a, b)| Op::Contact(a, b)),
        (0usize..8).prop_map(Op::Contacts),
        Just(Op::Pairs),
        (0usize..8).prop_map(Op::Stable),
        Just(Op::StableObjects),
        Just(Op::WorldStable),
        (0usize..8, any::<u64>()).prop_map(|(i, s)| Op::Sample(i, s)),
        Just(Op::Similar),
    ]
}

fn apply(w: &World, op: &Op) {
    let names = w.names();
    let name = |i: usize| {
        names
            .get(i % names.len().max(1))
            .cloned()
            .unwrap_or_default()
    };
    let c = ContactParams::default();
    let s = StabilityParams::default();
    match op {
        Op::Move(i, x, y) => {
            let _ = w.move_object(&name(*i), Pose::from_xyz(*x, *y, 0.76));
        }
        Op::Retract(i) => {
            let _ = w.retract(&name(*i));
        }
        Op::Assert(t) => {
            let _ = w.assert_object(
                TYPES[*t],
                "extra",
                Pose::from_xyz(0.0, 0.0, 0.8),
                &ObjectOptions::default(),
            );
        }
        Op::Contact(a, b) => {
            let _ = predicates::contact(w, &name(*a), &name(*b), &c);
        }
        Op::Contacts(a) => {
            let _ = predicates::contacts(w, &name(*a), &c);
        }
        Op::Pairs => {
            let _ = predicates::contact_pairs(w, &c);
        }
        Op::Stable(i) => {
            let _ = predicates::stable(w, &name(*i), &s);
        }
        Op::StableObjects => {
            let _ = predicates::stable_objects(w, &s);
        }
        Op::WorldStable => {
            let _ = predicates::world_stable(w, &s);
        }
        Op::Sample(i, seed) => {
            let options = PoseOnOptions {
                seed: *seed,
                ..PoseOnOptions::default()
            };
            if let Ok(mut sampler) = PoseOnSampler::new(w, "table", &name(*i), options) {
                for _ in 0..3 {
                    let _ = sampler.next_pose();
                }
            }
        }
        Op::Similar => {
            let _ = w.similar(&w.clone(), 1e-6);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn rust_operations_never_change_their_world(w in world_strategy(), ops in prop::collection::vec(op_strategy(), 1..8)) {
        let before = w.snapshot();
        for op in &ops {
            apply(&w, op);
            prop_assert_eq!(&before, &w.snapshot(), "changed by {:?}", op);
        }
    }
}

#[test]
fn robot_functions_and_relations_never_change_their_world() {
    let mut s = Session::with_seed(5).unwrap();
    s.eval("(define w (kitchen-world))").unwrap();
    let before = s.eval("(world-snapshot w)").unwrap()[0].to_string();
    for call in [
        "(set-joint-state w 'pr2 '((torso_lift_joint . 0.3)))",
        "(set-joint-state w 'pr2 '((torso_lift_joint . 9)))",
        "(set-robot-arm w 'pr2 'right 'torso_lift_link 'r_gripper_palm_link)",
        "(reachable? w 'pr2 'cup-1)",
        "(reachable-arms w 'pr2 'bowl-1)",
        "(ik w 'pr2 'left (make-pose 1.1 0.7 0.95))",
        "(blocking w 'pr2 'mondamin)",
        "(run* (o) (reachableo w 'pr2 o))",
        "(run* (o b) (blockingo w 'pr2 o b))",
        "(run 3 (l p) (link-poseo w 'pr2 l p))",
        "(assert-urdf w 'robby 'spatula-pr2 (make-pose -2 0 0))",
        "(assert-pose w 'base_link (make-pose 0 0 0))",
    ] {
        let _ = s.eval(call);
        let after = s.eval("(world-snapshot w)").unwrap()[0].to_string();
        assert_eq!(before, after, "changed by {call}");
    }
}

#[test]
fn scheme_functions_and_relations_never_change_their_world() {
    let mut s = Session::with_seed(11).unwrap();
    let calls = [
        "(assert-pose w (car (object-names w)) (make-pose 0 0 0.8))",
        "(retract-object w (car (object-names w)))",
        "(assert-object w 'mug 'another (make-pose 0 0 0.8))",
        "(contact-pairs w)",
        "(contacts w 'table)",
        "(stable-objects w)",
        "(world-stable? w)",
        "(stability-report w (car (reverse (object-names w))))",
        "(run 3 (p) (fresh (w2) (pose-ono w 'table (car (reverse (object-names w))) p) (assert-poseo w (car (reverse (object-names w))) p w2) (stableo w2 (car (reverse (object-names w))))))",
        "(run* (a b) (contacto w a b))",
        "(run* (o) (stableo w o))",
        "(run* (o p) (poseo w o p))",
        "(run* (q) (similar-worldo w q))",
        "(define-object-type w 'thing (list (sphere-shape 0.05)))",
        "(stable? w 'no-such-object)",
        "(assert-pose w 'table '((0 0) (0 0 0 1)))",
    ];
    let mut rng = 12345u64;
    for case in 0..12 {
        let n = 1 + case % 4;
        let mut world =
            String::from("(assert-object (make-world) 'table 'table (make-pose 0 0 0))");
        for k in 0..n {
            world = format!(
                "(assert-object {world} '{} 'o{k} (make-pose {} {} 0.75))",
                TYPES[(case + k) % TYPES.len()],
                -0.3 + 0.2 * k as f64,
                0.1 * (case % 3) as f64
            );
        }
        let setup = format!("(define w {world})");
        s.eval(&setup).unwrap();
        let before = s.eval("(world-snapshot w)").unwrap()[0].to_string();
        for _ in 0..6 {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let call = calls[(rng >> 33) as usize % calls.len()];
            let _ = s.eval(call);
            let after = s.eval("(world-snapshot w)").unwrap()[0].to_string();
            assert_eq!(before, after, "changed by {call}");
        }
    }
}
