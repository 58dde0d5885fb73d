//! Driving a robot's base from where it stands to a goal pose: the straight line if the
//! robot (with what it carries, in its current posture) passes along it without touching
//! anything, else a path found on an occupancy grid of the floor and checked the same way.
//!
//! The check sweeps the robot's collision shapes from pose to pose, at most `step` metres and
//! `turn_step` radians apart, turning linearly from the start's heading to the goal's along
//! the way (a holonomic base, as the PR2's). Parts that may be touched: the robot, what it
//! carries, what it stands on, anything whose top is within 2 cm of the floor under the robot
//! (floor tiles, rugs), and what it already touches where it stands (it is taken to free itself
//! from that).
//!
//! The grid: cells of `resolution` metres over the floor around the start and the goal, in
//! two layers: the robot driving at the start's heading and at the goal's, a cell occupied
//! when the robot's boxes (one per collision shape) turned to that heading would cover an
//! obstacle reaching into its height band; within 0.3 m of the start and the goal the
//! robot's own shapes, placed at each cell's centre, decide. A* (8-connected) goes from the
//! start in the first layer to the goal in the second, changing layers where the circle the
//! boxes sweep turning is free; each layer's run is shortened where the grid's line of sight
//! allows, and every leg is then swept. A leg that hits something marks the cell (or the
//! turn) where it did as occupied and the search runs again, at most `repairs` times. The
//! result is a path whose every checked pose is collision free.
//!
//! The search on the grid is `grid_search.rs`'s; this file sweeps what it finds.

use std::collections::VecDeque;
use std::sync::{Mutex, OnceLock};

use super::grid_search::{a_star, driven, Leg};
use super::sweep::{moved, names, Placed, Sweep};
use crate::costmap::{dilate, mark_covered, Footprint, Grid, Region};
use crate::geometry::Pose;
use crate::physics::ContactParams;
use crate::predicates::{self, PredicateError};
use crate::world::{to_parry_pose, Entity, World};

/// Parameters of the base path. Defaults in parentheses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathParams {
    /// Cell size of the floor grid, metres (0.05).
    pub resolution: f64,
    /// Largest distance between two checked poses, metres (0.05).
    pub step: f64,
    /// Largest turn between two checked poses, radians (0.1).
    pub turn_step: f64,
    /// How far around the start and the goal the grid reaches, metres (2.0).
    pub margin: f64,
    /// How many times a leg that hit something sends the search back (60).
    pub repairs: usize,
    /// What counts as touching.
    pub contact: ContactParams,
}

impl Default for PathParams {
    fn default() -> Self {
        PathParams {
            resolution: 0.05,
            step: 0.05,
            turn_step: 0.1,
            margin: 2.0,
            repairs: 60,
            contact: ContactParams::default(),
        }
    }
}

impl PathParams {
    fn validate(&self) -> Result<(), PredicateError> {
        let positive = [
            ("resolution", self.resolution),
            ("step", self.step),
            ("turn-step", self.turn_step),
            ("margin", self.margin),
        ];
        for (k, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(PredicateError::BadParameter(format!(
                    "path parameter {k} is {v}; it must be a positive number"
                )));
            }
        }
        Ok(())
    }
}

/// A path the base can drive.
#[derive(Clone, Debug, PartialEq)]
pub struct BasePath {
    /// The poses it drives through, the start first and the goal last.
    pub waypoints: Vec<Pose>,
    /// Its length on the floor, metres.
    pub length: f64,
    /// Whether it is the straight line.
    pub straight: bool,
    /// How many poses were checked for collisions.
    pub checked: usize,
}

/// What `base_path` found.
#[derive(Clone, Debug, PartialEq)]
pub enum Route {
    /// A path.
    Found(BasePath),
    /// No path: what blocks the way, and a sentence saying so.
    Blocked {
        /// The objects and links that blocked the legs tried, in world order.
        by: Vec<String>,
        /// Why, in a sentence.
        message: String,
    },
}

/// How many cells around the start and the goal the robot's own shapes decide (0.3 m).
const NEAR_CELLS: usize = 6;

/// How far above the robot's lowest point a part's top may be and still be floor.
const FLOOR_LEVEL: f64 = 0.02;

/// A path for `robot`'s base from where it stands to `goal` (its x, y and heading), carrying
/// `carried` (objects that move with it). An error for a goal off the floor the robot stands
/// on, unknown names or bad parameters. The last few answers are remembered by world value
/// (a `(to reach)` location's check and the `navigating` that follows ask the same).
pub fn base_path(
    w: &World,
    robot: &str,
    goal: &Pose,
    carried: &[String],
    params: &PathParams,
) -> Result<Route, PredicateError> {
    // A (to reach) location's check and the navigating that follows ask for the same path
    // in the same world value: the last few answers are kept.
    let key = (robot.to_string(), *goal, carried.to_vec(), *params);
    {
        let memo = memo().lock().unwrap_or_else(|p| p.into_inner());
        if let Some((_, _, route)) = memo.iter().find(|(k, mw, _)| *k == key && mw.same_value(w)) {
            return Ok(route.clone());
        }
    }
    let route = search_base_path(w, robot, goal, carried, params)?;
    let mut memo = memo().lock().unwrap_or_else(|p| p.into_inner());
    if memo.len() >= MEMO {
        memo.pop_front();
    }
    memo.push_back((key, w.clone(), route.clone()));
    Ok(route)
}

/// How many base paths are remembered.
const MEMO: usize = 8;

type MemoKey = (String, Pose, Vec<String>, PathParams);

fn memo() -> &'static Mutex<VecDeque<(MemoKey, World, Route)>> {
    static MEMO_PATHS: OnceLock<Mutex<VecDeque<(MemoKey, World, Route)>>> = OnceLock::new();
    MEMO_PATHS.get_or_init(Default::default)
}

/// [`base_path`] without its memory of the last answers: every call searches (what a
/// benchmark times).
pub fn search_base_path(
    w: &World,
    robot: &str,
    goal: &Pose,
    carried: &[String],
    params: &PathParams,
) -> Result<Route, PredicateError> {
    params.validate()?;
    let (ri, robot_object, _) = predicates::robot(w, robot)?;
    let start = robot_object.pose();
    let mut moving = vec![ri];
    for c in carried {
        moving.push(w.index_of(c).ok_or_else(|| w.unknown(c))?);
    }
    let supports = predicates::supports(w, robot, &params.contact)?
        .iter()
        .map(|x| w.resolve(x))
        .collect::<Result<Vec<_>, _>>()?;
    let floor = floor_region(w, &supports);
    goal_over_floor(w, robot, goal, &supports, floor)?;
    let mut skip = supports.clone();
    for name in predicates::collisions(w, robot, &params.contact)? {
        skip.push(w.resolve(&name)?);
    }
    let mut sweep = Sweep::new(w, &moving, &skip, params.contact);
    let parts: Vec<usize> = moving
        .iter()
        .flat_map(|&i| sweep.scene.object_parts(i))
        .collect();
    let shapes = sweep.shapes_of(parts.iter().copied());
    let (lo, hi) = bounds(&shapes);
    for q in 0..sweep.scene.len() {
        if !sweep.skipped(q) && (sweep.scene.aabb(q).maxs.z as f64) <= lo[2] + FLOOR_LEVEL {
            sweep.skip_entity(sweep.scene.part_entity(q));
        }
    }
    let mover = Mover {
        sweep: &sweep,
        shapes: &shapes,
        start: *start,
        params,
    };
    let goal = Pose::from_xyz_yaw(goal.xyz()[0], goal.xyz()[1], goal.xyz()[2], goal.yaw());
    let mut checked = 0;
    let straight = [*start, goal];
    let Some((_, _, first_hit)) = mover.first_hit(&straight, &mut checked) else {
        return Ok(Route::Found(BasePath {
            length: length(&straight),
            waypoints: straight.to_vec(),
            straight: true,
            checked,
        }));
    };
    // Around: the grid.
    let [sx, sy, _] = start.xyz();
    let [gx, gy, _] = goal.xyz();
    let mut region =
        Region::new(sx.min(gx), sy.min(gy), sx.max(gx), sy.max(gy)).grown(params.margin);
    if let Some(f) = floor {
        region = region.intersect(&f);
    }
    let mut grid = Grid::new(&region, params.resolution)
        .map_err(|e| PredicateError::BadParameter(e.to_string()))?;
    let obstacles: Vec<usize> = (0..sweep.scene.len())
        .filter(|&q| {
            let b = sweep.scene.aabb(q);
            !sweep.skipped(q)
                && (b.maxs.z as f64) >= lo[2] + FLOOR_LEVEL
                && (b.mins.z as f64) <= hi[2]
        })
        .collect();
    mark_covered(w, &obstacles, lo[2] + FLOOR_LEVEL, hi[2], &mut grid);
    let (Some(from), Some(to)) = (grid.cell_of(sx, sy), grid.cell_of(gx, gy)) else {
        return Ok(blocked(w, robot, start, &goal, first_hit, params));
    };
    let mut hit_by = first_hit;
    // Two layers of the grid: the robot driving at the start's heading and at the goal's,
    // each with its footprint at that heading; it may turn from one to the other where the
    // circle it sweeps turning is free (where it stands and at the goal: checked by the sweep).
    let (h0, h1) = (start.yaw(), goal.yaw());
    let local = own_boxes(&shapes, start);
    let res = params.resolution;
    let mut layers = [
        dilate(&grid, &turned_offsets(&local, h0, res)),
        dilate(&grid, &turned_offsets(&local, h1, res)),
    ];
    let mut turn = dilate(&grid, &Footprint::Disc(turning_radius(&local)).offsets(res));
    // Near where the robot stands and where it goes, the boxes are too coarse (a goal
    // between a table and a counter is often closer to both than a box allows): there the
    // robot's own shapes decide, placed at each cell's centre.
    for (l, heading) in [(0, h0), (1, h1)] {
        for c in [from, to] {
            mover.refine(&mut layers[l], &grid, c, heading, NEAR_CELLS);
        }
    }
    turn.set(from.0, from.1, 0.0);
    turn.set(to.0, to.1, 0.0);
    let mut search = Search {
        grid: &grid,
        layers,
        turn,
        from,
        to,
    };
    if let Some(path) = mover.repaired(&mut search, &goal, &mut hit_by, &mut checked) {
        return Ok(Route::Found(path));
    }
    hit_by.sort();
    Ok(blocked(w, robot, start, &goal, hit_by, params))
}

/// An error unless the goal is over the floor the robot stands on (when it stands on one).
fn goal_over_floor(
    w: &World,
    robot: &str,
    goal: &Pose,
    supports: &[Entity],
    floor: Option<Region>,
) -> Result<(), PredicateError> {
    let Some(f) = floor else { return Ok(()) };
    let [x, y, _] = goal.xyz();
    if f.contains(x, y) {
        return Ok(());
    }
    Err(PredicateError::BadParameter(format!(
        "the goal ({x:.3} {y:.3}) is off the floor {robot} stands on ({}), which spans {}; give a pose over it",
        names(w, supports).join(", "),
        f.describe()
    )))
}

/// The A* search around what is in the way: the grid, its two heading layers and its
/// turning layer (1 where blocked), the start and goal cells.
struct Search<'g> {
    grid: &'g Grid,
    layers: [Grid; 2],
    turn: Grid,
    from: (usize, usize),
    to: (usize, usize),
}

fn blocked(
    w: &World,
    robot: &str,
    start: &Pose,
    goal: &Pose,
    by: Vec<Entity>,
    params: &PathParams,
) -> Route {
    let by = names(w, &by);
    Route::Blocked {
        message: format!(
            "no way for {robot} from {} to {}: the straight line is blocked by {} and no path around it on the floor ({} m cells) is free",
            xy(start),
            xy(goal),
            by.join(", "),
            params.resolution
        ),
        by,
    }
}

fn xy(p: &Pose) -> String {
    let [x, y, _] = p.xyz();
    format!("({x:.3} {y:.3})")
}

/// The floor's extent: what the robot stands on, seen from above.
fn floor_region(w: &World, supports: &[Entity]) -> Option<Region> {
    supports
        .iter()
        .map(|&e| {
            let (lo, hi) = w.entity_aabb(e);
            Region::new(lo[0], lo[1], hi[0], hi[1])
        })
        .reduce(|a, b| a.union(&b))
}

fn bounds(shapes: &Placed) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for (s, p) in shapes {
        let b = s.compute_aabb(p);
        for k in 0..3 {
            lo[k] = lo[k].min(b.mins[k] as f64);
            hi[k] = hi[k].max(b.maxs[k] as f64);
        }
    }
    (lo, hi)
}

/// The boxes the robot's shapes cover on the floor in its own frame, one per shape:
/// `[x0, x1, y0, y1]` each. A posture with the arms out is two thin arms, not one wide box.
fn own_boxes(shapes: &Placed, start: &Pose) -> Vec<[f64; 4]> {
    let to_robot = to_parry_pose(&Pose::from_isometry(start.isometry().inverse()));
    moved(shapes, &to_robot)
        .iter()
        .map(|(s, p)| {
            let b = s.compute_aabb(p);
            [
                b.mins.x as f64,
                b.maxs.x as f64,
                b.mins.y as f64,
                b.maxs.y as f64,
            ]
        })
        .collect()
}

/// Cell offsets the robot's boxes, turned to `heading`, cover from a cell's centre: cells
/// whose centre lies within a box grown by half a cell's diagonal (any part of the cell).
/// The path's waypoints are cell centres, and its legs are swept exactly afterwards.
fn turned_offsets(boxes: &[[f64; 4]], heading: f64, r: f64) -> Vec<(isize, isize)> {
    let grow = r * std::f64::consts::FRAC_1_SQRT_2;
    let k = (turning_radius(boxes) / r).ceil() as isize + 2;
    let (sin, cos) = heading.sin_cos();
    let mut out = Vec::new();
    for dj in -k..=k {
        for di in -k..=k {
            let (x, y) = (di as f64 * r, dj as f64 * r);
            // The offset in the robot's frame.
            let (u, v) = (cos * x + sin * y, -sin * x + cos * y);
            let inside = |&[x0, x1, y0, y1]: &[f64; 4]| {
                u >= x0 - grow && u <= x1 + grow && v >= y0 - grow && v <= y1 + grow
            };
            if boxes.iter().any(inside) {
                out.push((di, dj));
            }
        }
    }
    out
}

/// The radius of the circle the robot's boxes sweep turning about its origin.
fn turning_radius(boxes: &[[f64; 4]]) -> f64 {
    boxes
        .iter()
        .map(|[x0, x1, y0, y1]| x0.abs().max(x1.abs()).hypot(y0.abs().max(y1.abs())))
        .fold(0.0, f64::max)
}

/// Sweeps the moving shapes along a polyline of base poses.
struct Mover<'a> {
    sweep: &'a Sweep,
    shapes: &'a Placed,
    start: Pose,
    params: &'a PathParams,
}

impl Mover<'_> {
    /// Whether the robot's shapes, its base at `p`, touch something: what, if so.
    fn hits_at(&self, p: &Pose) -> Vec<Entity> {
        let from_start = Pose::from_isometry(self.start.isometry().inverse());
        let delta = to_parry_pose(&p.compose(&from_start));
        self.sweep.hits(&moved(self.shapes, &delta))
    }

    /// Sets the cells of `layer` within `k` cells of `c` by the robot's shapes placed at
    /// their centres at `heading` (free where they touch nothing); `c` itself is free (its
    /// pose was checked as it is).
    fn refine(&self, layer: &mut Grid, grid: &Grid, c: (usize, usize), heading: f64, k: usize) {
        let z = self.start.xyz()[2];
        for j in c.1.saturating_sub(k)..=(c.1 + k).min(grid.ny() - 1) {
            for i in c.0.saturating_sub(k)..=(c.0 + k).min(grid.nx() - 1) {
                let (x, y) = grid.center(i, j);
                let busy = (i, j) != c
                    && !self
                        .hits_at(&Pose::from_xyz_yaw(x, y, z, heading))
                        .is_empty();
                layer.set(i, j, if busy { 1.0 } else { 0.0 });
            }
        }
    }

    /// The first checked pose along `poses` where the robot touches something, and what.
    /// Paths found by A* on the grid and swept, each hit marking the cell (or the turn) it
    /// happened in as blocked, at most `repairs` times after the first: the first path
    /// that hits nothing, or none (what was hit added to `hit_by`).
    fn repaired(
        &self,
        s: &mut Search,
        goal: &Pose,
        hit_by: &mut Vec<Entity>,
        checked: &mut usize,
    ) -> Option<BasePath> {
        let nx = s.grid.nx();
        for _ in 0..=self.params.repairs {
            let states = a_star(&s.layers, &s.turn, s.from, s.to)?;
            let (waypoints, legs) = driven(&s.layers, &states, &self.start, goal);
            let Some((leg, at, by)) = self.first_hit(&waypoints, checked) else {
                return Some(BasePath {
                    length: length(&waypoints),
                    waypoints,
                    straight: false,
                    checked: *checked,
                });
            };
            for e in by {
                if !hit_by.contains(&e) {
                    hit_by.push(e);
                }
            }
            let [x, y, _] = at.xyz();
            let c = s.grid.cell_of(x, y)?;
            let marked = match legs[leg] {
                Leg::Turn(t) => &mut s.turn.values_mut()[t.1 * nx + t.0],
                Leg::Drive(_) if c == s.from || c == s.to => return None,
                Leg::Drive(l) => &mut s.layers[l].values_mut()[c.1 * nx + c.0],
            };
            if *marked > 0.0 {
                return None;
            }
            *marked = 1.0;
        }
        None
    }

    fn first_hit(&self, poses: &[Pose], checked: &mut usize) -> Option<(usize, Pose, Vec<Entity>)> {
        for (index, leg) in poses.windows(2).enumerate() {
            let (a, b) = (&leg[0], &leg[1]);
            let turn = angle_between(a.yaw(), b.yaw());
            let n = ((a.distance(b) / self.params.step).ceil())
                .max((turn.abs() / self.params.turn_step).ceil())
                .max(1.0) as usize;
            for k in 1..=n {
                let t = k as f64 / n as f64;
                let [ax, ay, az] = a.xyz();
                let [bx, by, bz] = b.xyz();
                let p = Pose::from_xyz_yaw(
                    ax + t * (bx - ax),
                    ay + t * (by - ay),
                    az + t * (bz - az),
                    a.yaw() + t * turn,
                );
                *checked += 1;
                let hits = self.hits_at(&p);
                if !hits.is_empty() {
                    return Some((index, p, hits));
                }
            }
        }
        None
    }
}

/// `b - a`, wrapped into `[-pi, pi]`.
fn angle_between(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

fn length(poses: &[Pose]) -> f64 {
    poses
        .windows(2)
        .map(|l| {
            let ([ax, ay, _], [bx, by, _]) = (l[0].xyz(), l[1].xyz());
            (bx - ax).hypot(by - ay)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_turn_the_short_way() {
        assert!((angle_between(3.0, -3.0) - (std::f64::consts::TAU - 6.0)).abs() < 1e-12);
        assert!((angle_between(0.5, 0.2) + 0.3).abs() < 1e-12);
    }
}
