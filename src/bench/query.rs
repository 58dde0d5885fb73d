//! SCENE.md's query, "put the cup down": candidates drawn as § 7 draws them, each checked
//! left to right (§ 8) by `stable`, `visible` and `reachable` on the world with the cup
//! moved there, stopping at the first that fails.

use std::time::{Duration, Instant};

use anyhow::{Context, Result};

use super::NumpyRng;
use crate::designators::resolve::{batch_size, check_all, first_failure};
use crate::physics::{Judge, ObjectMotion, StabilityParams};
use crate::predicates::{self, ReachParams, VisibilityParams};
use crate::render::Camera;
use crate::world::{Pose, World};

/// The region candidates are drawn from (§ 7): a rectangle of the counter, clipped by a
/// disc around the robot.
pub const REGION: ([f64; 2], [f64; 2]) = ([1.2475, 0.30], [1.8225, 1.10]);
/// The disc: centre and radius.
pub const DISC: ([f64; 2], f64) = ([0.55, 0.70], 1.05);
/// The cup's z at every candidate: its bottom 2 mm above the counter.
pub const CANDIDATE_Z: f64 = 0.8557;

/// § 9.3: the reach target lies this far above the cup's origin (the middle of the 16 cm
/// cup), metres.
pub const SCENE_GRASP_HEIGHT: f64 = 0.08;
/// SCENE.md § 10's pose with the cup's centre 2 cm beyond the counter's front edge.
pub const BAD: [f64; 3] = [1.22, 0.55, 0.8557];

/// The candidates of one seed, in order (§ 7's rule with numpy's generator).
pub struct Candidates {
    rng: NumpyRng,
}

impl Candidates {
    /// The candidates of `seed`.
    pub fn new(seed: u64) -> Candidates {
        Candidates {
            rng: NumpyRng::new(seed),
        }
    }
}

impl Iterator for Candidates {
    type Item = (f64, f64);

    fn next(&mut self) -> Option<(f64, f64)> {
        loop {
            let x = self.rng.uniform(REGION.0[0], REGION.1[0]);
            let y = self.rng.uniform(REGION.0[1], REGION.1[1]);
            let ([cx, cy], r) = DISC;
            if (x - cx).powi(2) + (y - cy).powi(2) <= r * r {
                return Some((x, y));
            }
        }
    }
}

/// The scene and the predicates' parameters the query runs with.
#[derive(Clone, Debug)]
pub struct Query {
    /// The base state: the cup anywhere (it is moved to each candidate).
    pub world: World,
    /// The robot's camera (§ 9.2).
    pub camera: Camera,
    /// § 9.1: 0.5 s, moved = 1 cm or 0.03 rad between the start and the end.
    pub stability: StabilityParams,
    /// § 9.2: the three renders, visible at 0.9.
    pub visibility: VisibilityParams,
    /// § 9.3's tolerances: the tool within 1 cm of its target, its orientation not checked
    /// ([`scene_reach`]; the targets are [`Query::reachable`]'s).
    pub reach: ReachParams,
}

/// Which conjunct turned a candidate down, or none.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// It passed all three.
    Solution,
    /// `stable(cup)` failed.
    Unstable,
    /// `visible(camera, milk)` failed.
    Hidden,
    /// `reachable(robot, cup)` failed.
    Unreachable,
}

/// What one candidate cost and how it ended.
#[derive(Clone, Debug)]
pub struct Checked {
    /// Where.
    pub at: (f64, f64),
    /// The first conjunct that failed.
    pub verdict: Verdict,
    /// Time in each predicate that ran: stable, visible, reachable.
    pub time: [Duration; 3],
}

/// The first solutions of one seed.
#[derive(Clone, Debug)]
pub struct Run {
    /// Candidates checked, in order.
    pub checked: Vec<Checked>,
    /// Wall time of the whole run.
    pub total: Duration,
}

impl Run {
    /// The solutions found.
    pub fn solutions(&self) -> Vec<(f64, f64)> {
        self.checked
            .iter()
            .filter(|c| c.verdict == Verdict::Solution)
            .map(|c| c.at)
            .collect()
    }

    /// How many candidates each conjunct rejected: stable, visible, reachable.
    pub fn rejected(&self) -> [usize; 3] {
        let count = |v| self.checked.iter().filter(|c| c.verdict == v).count();
        [
            count(Verdict::Unstable),
            count(Verdict::Hidden),
            count(Verdict::Unreachable),
        ]
    }

    /// Time spent in each predicate: stable, visible, reachable.
    pub fn predicate_time(&self) -> [Duration; 3] {
        let mut t = [Duration::ZERO; 3];
        for c in &self.checked {
            for (a, b) in t.iter_mut().zip(c.time) {
                *a += b;
            }
        }
        t
    }
}

impl Query {
    /// The query on the benchmark scene of `dir` (`../shared/data/pycram`), in its base
    /// state: the objects settled for 2 s (§ 4).
    pub fn on_bench_scene(dir: &std::path::Path) -> Result<Query> {
        // § 9.1 simulates whatever the placement: a cup placed into the bowl is pushed
        // out, and stays stable if by less than 1 cm.
        let stability = StabilityParams {
            max_rotation: 0.03,
            judge: Judge::Final,
            max_overlap: f64::INFINITY,
            ..StabilityParams::default()
        };
        let nominal = crate::bench_scene::bench_world_with_objects(dir)?;
        let world = crate::physics::settled(&nominal, 2.0, &stability);
        let camera = crate::bench_scene::bench_camera(&world)?;
        Ok(Query {
            world,
            camera,
            stability,
            visibility: VisibilityParams::default(),
            reach: scene_reach(),
        })
    }

    /// The world with the cup at `(x, y)` on the counter.
    pub fn place(&self, x: f64, y: f64) -> Result<World> {
        Ok(self
            .world
            .move_object("cup", Pose::from_xyz(x, y, CANDIDATE_Z))?)
    }

    /// What `params`' simulation of `w` (the cup at a candidate) did to the cup: how far
    /// it moved and turned, and whether that is a move.
    pub fn cup_motion(&self, w: &World, params: &StabilityParams) -> Result<ObjectMotion> {
        Ok(self.cup_motion_and_rest(w, params)?.0)
    }

    /// [`cup_motion`](Self::cup_motion), and whether it was decided without simulating.
    pub fn cup_motion_and_rest(
        &self,
        w: &World,
        params: &StabilityParams,
    ) -> Result<(ObjectMotion, bool)> {
        let report = predicates::stability_report(w, "cup", params)?;
        let cup = w
            .index_of("cup")
            .context("the benchmark world has the cup")?;
        let motion = *report
            .motion(cup)
            .context("the cup is simulated (it is dynamic)")?;
        Ok((motion, report.rest.is_some()))
    }

    /// SCENE.md § 9.3's `reachable` of the cup in `w`: the tool frame of the right arm,
    /// then the left, within 1 cm of the cup's origin raised by 8 cm, aiming for the side
    /// grasp's world orientation (the gripper's x along world +x) and then the top grasp's
    /// (x down). spatula's own `reachable?` aims at the middle of the cup's bounding box and
    /// turns the side grasp towards the object from the robot, so at the reach limit it
    /// can answer differently; `spatula bench --verdicts` reports it beside this.
    pub fn reachable(&self, w: &World) -> Result<bool> {
        let [x, y, z] = w.object("cup")?.pose().xyz();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for arm in ["right", "left"] {
            for grasp in [[0.0, 0.0, 0.0, 1.0], [0.0, h, 0.0, h]] {
                let target = Pose::try_new([x, y, z + SCENE_GRASP_HEIGHT], grasp)?;
                if predicates::reach_pose(w, "pr2", arm, &target, &self.reach)?
                    .result
                    .success
                {
                    return Ok(true);
                }
            }
        }
        Ok(false)
    }

    /// Checks one candidate, left to right, stopping at the first conjunct that fails.
    pub fn check(&self, x: f64, y: f64) -> Result<Checked> {
        let w = self.place(x, y)?;
        let mut time = [Duration::ZERO; 3];
        let t = Instant::now();
        let stable = predicates::stable(&w, "cup", &self.stability)?;
        time[0] = t.elapsed();
        let verdict = if !stable {
            Verdict::Unstable
        } else {
            let t = Instant::now();
            let visible = predicates::visible(&w, &self.camera, "milk", &self.visibility)?;
            time[1] = t.elapsed();
            if !visible {
                Verdict::Hidden
            } else {
                let t = Instant::now();
                let reachable = self.reachable(&w)?;
                time[2] = t.elapsed();
                if reachable {
                    Verdict::Solution
                } else {
                    Verdict::Unreachable
                }
            }
        };
        Ok(Checked {
            at: (x, y),
            verdict,
            time,
        })
    }

    /// [`check`](Self::check) with the three conjuncts run side by side (on the current
    /// rayon pool) and read left to right: the same verdict, and the time of each.
    pub fn check_side_by_side(&self, x: f64, y: f64) -> Result<Checked> {
        let w = self.place(x, y)?;
        let timed = |f: &(dyn Fn() -> Result<bool> + Sync)| {
            let t = Instant::now();
            let r = f();
            (r, t.elapsed())
        };
        let ((s, ts), ((v, tv), (r, tr))) = rayon::join(
            || timed(&|| Ok(predicates::stable(&w, "cup", &self.stability)?)),
            || {
                rayon::join(
                    || {
                        timed(&|| {
                            Ok(predicates::visible(
                                &w,
                                &self.camera,
                                "milk",
                                &self.visibility,
                            )?)
                        })
                    },
                    || timed(&|| self.reachable(&w)),
                )
            },
        );
        let verdict = match first_failure(vec![s, v, r])? {
            Some(0) => Verdict::Unstable,
            Some(1) => Verdict::Hidden,
            Some(_) => Verdict::Unreachable,
            None => Verdict::Solution,
        };
        Ok(Checked {
            at: (x, y),
            verdict,
            time: [ts, tv, tr],
        })
    }

    /// Candidates of `seed` in order until `n` solutions (or `limit` candidates).
    pub fn run(&self, seed: u64, n: usize, limit: usize) -> Result<Run> {
        self.run_on(seed, n, limit, 1)
    }

    /// [`run`](Self::run) with candidates checked on `threads` threads, a batch at a
    /// time and each candidate's conjuncts side by side; what was checked past the `n`-th
    /// solution is dropped, so the answer is the serial one.
    pub fn run_on(&self, seed: u64, n: usize, limit: usize, threads: usize) -> Result<Run> {
        let t = Instant::now();
        let mut checked = Vec::new();
        let mut found = 0;
        let mut candidates = Candidates::new(seed).take(limit);
        'search: for k in 0.. {
            let round: Vec<(f64, f64)> = candidates.by_ref().take(batch_size(threads, k)).collect();
            if round.is_empty() {
                break;
            }
            let check = |&(x, y): &(f64, f64)| {
                if threads == 1 {
                    self.check(x, y)
                } else {
                    self.check_side_by_side(x, y)
                }
            };
            for c in check_all(threads, &round, check) {
                let c = c?;
                found += usize::from(c.verdict == Verdict::Solution);
                checked.push(c);
                if found == n {
                    break 'search;
                }
            }
        }
        Ok(Run {
            checked,
            total: t.elapsed(),
        })
    }
}

/// SCENE.md § 9.3's tolerances: the tool within 1 cm of its target, its orientation not
/// checked (the IK still aims for it). [`Query::reachable`] gives the targets.
pub fn scene_reach() -> ReachParams {
    let mut p = ReachParams::default();
    p.ik.position_tolerance = 0.01;
    p.ik.orientation_tolerance = f64::INFINITY;
    p
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn candidates_lie_in_the_region_and_the_disc() {
        for (x, y) in Candidates::new(3).take(500) {
            assert!((REGION.0[0]..=REGION.1[0]).contains(&x));
            assert!((REGION.0[1]..=REGION.1[1]).contains(&y));
            assert!((x - 0.55).powi(2) + (y - 0.70).powi(2) <= 1.05 * 1.05);
        }
        let a: Vec<_> = Candidates::new(7).take(5).collect();
        let b: Vec<_> = Candidates::new(7).take(5).collect();
        assert_eq!(a, b);
    }
}
