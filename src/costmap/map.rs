//! Costmaps: the product of a set of constraints over one grid, normalised to a
//! probability distribution, and sampled for poses.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

use super::check::{check, check_options, CostmapOptions};
use super::constraint::Constraint;
use super::generators::{self, anchor, Context, Placed};
use super::grid::{Grid, Region};
use super::levels;
use super::raster::Footprint;
use super::surface::{base_height, upright_part, YawMode};
use super::CostmapError;
use crate::world::{Entity, Pose, World};

/// See the module docs. Built by [`Costmap::build`]; immutable; sampled through
/// [`Costmap::sample`] or a [`CostmapSampler`].
#[derive(Clone, Debug)]
pub struct Costmap {
    constraints: Vec<Constraint>,
    grid: Grid,
    /// Indices of the cells with a value > 0, and their cumulative values.
    cells: Vec<u32>,
    cumulative: Vec<f64>,
    placed: Option<String>,
    rotation: UnitQuaternion<f64>,
    yaw: YawMode,
    /// z of a sample: its origin's height.
    z: f64,
    /// With several surfaces, the z of each cell in `cells`.
    cell_z: Option<Vec<f64>>,
    height: f64,
    options: CostmapOptions,
}

impl Costmap {
    /// The costmap of `constraints` in `world`.
    ///
    /// The grid covers the overlap of the bounded constraints (`on`, `reachable`,
    /// `gaussian`, `visibility-range`, `near`, `region`), or the scene when none is
    /// bounded. Samples' height puts the placed object's lowest point on the first `on`
    /// support's top (plus the gap); without `on` it keeps the object's height, without a
    /// placed object it is the support's top (or 0). A support read from a URDF (a whole
    /// model, not one of its links) has a top per surface (see `levels.rs`): the costmap
    /// is the sum of one product per surface, each sample at its cell's surface.
    ///
    /// Fails on unknown objects, bad options, constraints whose areas do not overlap,
    /// supports without a top surface, and a product that is zero everywhere (the
    /// message names the constraints whose product vanished).
    pub fn build(
        world: &World,
        constraints: &[Constraint],
        options: &CostmapOptions,
    ) -> Result<Costmap, CostmapError> {
        check_options(options)?;
        for c in constraints {
            check(c)?;
        }
        let setup = Setup::new(world, constraints)?;
        let inside = constraints
            .iter()
            .any(|c| matches!(c, Constraint::Inside { .. }));
        let levels = match setup.supports.first() {
            Some((name, _)) if inside => {
                let c = crate::containers::container(world, name)?;
                c.inside.floors.iter().map(|&(z, _)| Some(z)).collect()
            }
            Some((name, e)) if levels::has_levels(world, *e) => {
                let tops =
                    levels::levels(world, *e, options.resolution, options.surface_tolerance)?;
                if tops.is_empty() {
                    return Err(CostmapError::NoSurface(format!(
                        "`{name}` has no upward-facing surface: seen from above, no {} m cells of it lie flat within {} m",
                        options.resolution, options.surface_tolerance
                    )));
                }
                tops.into_iter().map(Some).collect()
            }
            _ => vec![None],
        };
        let surfaces = levels.first().is_some_and(Option::is_some);
        let several = levels.len() > 1;
        let mut made = Vec::new();
        let mut first_error = None;
        for level in levels {
            match setup.product(world, constraints, options, level) {
                Ok(p) => made.push(p),
                // A surface the object does not fit on, or where the other constraints
                // vanish, leaves the others.
                Err(e) if several => {
                    first_error.get_or_insert(e);
                }
                Err(e) => return Err(e),
            }
        }
        let Some(first) = made.first() else {
            return Err(first_error.expect("a level failed"));
        };
        let (mut grid, cell_z) = if !surfaces {
            (first.grid.clone(), None)
        } else if inside {
            // A container's floors are flat where its cells are kept: each at its height.
            let (grid, z) = combine(&made)?;
            (grid, Some(z))
        } else {
            let (_, support) = setup.supports[0];
            let (grid, mut z) = combine(&made)?;
            // Each cell's samples stand on the cell's own height (a level's cells lie
            // within the tolerance below its top).
            let parts = crate::physics::CollisionScene::of(world).entity_parts(support);
            let tops = super::raster::top_heights(world, &parts, &grid);
            let stride = grid.nx() + 1;
            for (k, zk) in z.iter_mut().enumerate() {
                let (i, j) = (k % grid.nx(), k / grid.nx());
                let top = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                    .map(|(a, b)| tops[b * stride + a])
                    .into_iter()
                    .fold(f64::NEG_INFINITY, f64::max);
                if zk.is_finite() && top.is_finite() {
                    *zk = match &setup.placed {
                        Some(_) => top + options.gap - setup.base,
                        None => top,
                    };
                }
            }
            (grid, Some(z))
        };
        if !grid.normalize() {
            return Err(zero_product(&first.factors, &grid, &first.bounded_by));
        }
        let mut cells = Vec::with_capacity(grid.nonzero());
        let mut cumulative = Vec::with_capacity(cells.capacity());
        let mut zs = Vec::new();
        let mut total = 0.0;
        for (k, v) in grid.values().iter().enumerate() {
            if *v > 0.0 {
                total += v;
                cells.push(k as u32);
                cumulative.push(total);
                if let Some(z) = &cell_z {
                    zs.push(z[k]);
                }
            }
        }
        let height = made
            .iter()
            .map(|p| p.height)
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(Costmap {
            constraints: constraints.to_vec(),
            grid,
            cells,
            cumulative,
            placed: setup.placed.map(|p| p.name),
            rotation: setup.rotation,
            yaw: setup.yaw,
            z: first.z,
            cell_z: cell_z.map(|_| zs),
            height,
            options: *options,
        })
    }

    /// The normalised grid (values sum to 1).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The Scheme call that builds it again in the world bound to `world` (a name):
    /// `(make-costmap w (placing 'cup-1) (on 'counter) ... 'resolution 0.025)`.
    pub fn to_scheme(&self, world: &str) -> String {
        let mut out = format!("(make-costmap {world}");
        for c in &self.constraints {
            out.push(' ');
            out.push_str(&c.to_scheme());
        }
        let o = &self.options;
        let d = CostmapOptions::default();
        for (key, v, default) in [
            ("resolution", o.resolution, d.resolution),
            ("gap", o.gap, d.gap),
            ("tolerance", o.surface_tolerance, d.surface_tolerance),
        ] {
            if v != default {
                out.push_str(&format!(" '{key} {v}"));
            }
        }
        out.push(')');
        out
    }

    /// The constraints it was made of.
    pub fn constraints(&self) -> &[Constraint] {
        &self.constraints
    }

    /// The constraints as a product: `placing mug × on counter × occupancy (padding 0.020 m)`.
    pub fn describe(&self) -> String {
        self.constraints
            .iter()
            .map(|c| c.describe())
            .collect::<Vec<_>>()
            .join(" × ")
    }

    /// The object the samples are poses for.
    pub fn placed(&self) -> Option<&str> {
        self.placed.as_deref()
    }

    /// The plane height samples are placed at (a support's top; the highest of its surfaces
    /// for a support with several), metres.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Number of cells with a value > 0.
    pub fn support_cells(&self) -> usize {
        self.cells.len()
    }

    /// Probability of the cell holding `(x, y)`; 0 outside the grid.
    pub fn value(&self, x: f64, y: f64) -> f64 {
        self.grid.value_at(x, y)
    }

    /// One pose: a cell drawn with its probability (binary search of the cumulative
    /// sums), a point uniformly inside it, the height of the placing rule and the
    /// orientation of the orientation constraint.
    pub fn sample(&self, rng: &mut impl Rng) -> Pose {
        let total = *self.cumulative.last().expect("a costmap has a cell > 0");
        let u = rng.random::<f64>() * total;
        let k = self
            .cumulative
            .partition_point(|&c| c <= u)
            .min(self.cells.len() - 1);
        let cell = self.cells[k] as usize;
        let (i, j) = (cell % self.grid.nx(), cell / self.grid.nx());
        let (x0, y0) = self.grid.corner(i, j);
        let r = self.grid.resolution();
        let x = x0 + rng.random::<f64>() * r;
        let y = y0 + rng.random::<f64>() * r;
        let turn = match self.yaw {
            YawMode::Random => rng.random::<f64>(),
            _ => 0.0,
        };
        let rotation = self.yaw.rotation(self.rotation, x, y, turn);
        let z = self.cell_z.as_ref().map_or(self.z, |z| z[k]);
        Pose::from_isometry(Isometry3::from_parts(Translation3::new(x, y, z), rotation))
    }

    /// An infinite, seeded stream of samples.
    pub fn sampler(self: &Arc<Self>, seed: u64) -> CostmapSampler {
        CostmapSampler {
            map: self.clone(),
            rng: Pcg64::seed_from_u64(seed),
            drawn: 0,
            seed,
        }
    }
}

/// An infinite stream of a costmap's samples; the same seed gives the same poses.
#[derive(Clone, Debug)]
pub struct CostmapSampler {
    map: Arc<Costmap>,
    rng: Pcg64,
    drawn: u64,
    seed: u64,
}

impl CostmapSampler {
    /// The costmap sampled.
    pub fn costmap(&self) -> &Arc<Costmap> {
        &self.map
    }

    /// Number of poses drawn so far.
    pub fn drawn(&self) -> u64 {
        self.drawn
    }

    /// The seed the stream started from.
    pub fn seed(&self) -> u64 {
        self.seed
    }
}

impl Iterator for CostmapSampler {
    type Item = Pose;

    fn next(&mut self) -> Option<Pose> {
        self.drawn += 1;
        Some(self.map.sample(&mut self.rng))
    }
}

/// What every level of a costmap shares: the object placed, its orientation, the supports.
struct Setup {
    supports: Vec<(String, Entity)>,
    placed: Option<Placed>,
    rotation: UnitQuaternion<f64>,
    yaw: YawMode,
    /// Height of the placed object's lowest point above its origin, metres.
    base: f64,
}

/// One level's product of the constraints, not yet normalised.
struct Product<'c> {
    grid: Grid,
    factors: Vec<(&'c Constraint, Grid)>,
    bounded_by: String,
    /// z of its samples.
    z: f64,
    /// The support's top it places on.
    height: f64,
}

impl Setup {
    fn new(world: &World, constraints: &[Constraint]) -> Result<Setup, CostmapError> {
        let placing: Vec<&String> = constraints
            .iter()
            .filter_map(|c| match c {
                Constraint::Placing(n) => Some(n),
                _ => None,
            })
            .collect();
        if placing.len() > 1 {
            return Err(CostmapError::BadParameter(format!(
                "a costmap places one object; got placing {}",
                placing
                    .iter()
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join(" and ")
            )));
        }
        let turns: Vec<&Constraint> = constraints
            .iter()
            .filter(|c| matches!(c, Constraint::Orientation(_) | Constraint::Facing(_)))
            .collect();
        if turns.len() > 1 {
            return Err(CostmapError::BadParameter(format!(
                "a costmap takes one orientation; got {}",
                turns
                    .iter()
                    .map(|c| c.describe())
                    .collect::<Vec<_>>()
                    .join(" and ")
            )));
        }
        let yaw = match turns.first() {
            Some(Constraint::Orientation(y)) => *y,
            Some(Constraint::Facing(a)) => {
                let (x, y) = anchor(world, a)?;
                YawMode::Facing(x, y)
            }
            _ if placing.is_empty() => YawMode::Fixed(0.0),
            _ => YawMode::Keep,
        };
        let supports: Vec<(String, Entity)> = constraints
            .iter()
            .filter_map(|c| match c {
                Constraint::On { support, .. } => Some(support),
                Constraint::Inside { container } => Some(container),
                _ => None,
            })
            .map(|s| world.resolve(s).map(|e| (s.clone(), e)))
            .collect::<Result<_, _>>()?;
        let Some(name) = placing.first() else {
            return Ok(Setup {
                supports,
                placed: None,
                rotation: UnitQuaternion::identity(),
                yaw,
                base: 0.0,
            });
        };
        let index = world.index_of(name).ok_or_else(|| world.unknown(name))?;
        let o = world.object(name)?;
        if let Some((s, _)) = supports.iter().find(|(_, e)| e.object() == index) {
            return Err(CostmapError::BadParameter(format!(
                "cannot place `{name}` on `{s}`, a part of itself; name another support"
            )));
        }
        let current = o.pose().isometry().rotation;
        let upright = upright_part(yaw, current);
        let at = Pose::from_isometry(Isometry3::from_parts(Translation3::identity(), upright));
        let (lo, hi) = o.aabb_at(&at);
        let footprint = match yaw {
            YawMode::Keep => Footprint::Rect(lo[0], hi[0], lo[1], hi[1]),
            YawMode::Fixed(a) => {
                let turned = Pose::from_isometry(Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(&nalgebra::Vector3::z_axis(), a),
                ));
                let (l, h) = o.aabb_at(&turned);
                Footprint::Rect(l[0], h[0], l[1], h[1])
            }
            _ => {
                let r = [lo[0], hi[0]]
                    .iter()
                    .flat_map(|x| [lo[1], hi[1]].map(|y| (x * x + y * y).sqrt()))
                    .fold(0.0, f64::max);
                Footprint::Disc(r)
            }
        };
        Ok(Setup {
            supports,
            placed: Some(Placed {
                name: name.to_string(),
                index,
                footprint,
                height: hi[2] - lo[2],
            }),
            rotation: current,
            yaw,
            base: base_height(o, upright),
        })
    }

    /// The product of the constraints with the first support's top at `level` (its own
    /// top when `None`).
    fn product<'c>(
        &self,
        world: &World,
        constraints: &'c [Constraint],
        options: &CostmapOptions,
        level: Option<f64>,
    ) -> Result<Product<'c>, CostmapError> {
        let height = match (self.supports.first(), &self.placed, level) {
            (Some(_), _, Some(top)) => top,
            (Some((_, e)), _, None) => world.entity_aabb(*e).1[2],
            (None, Some(p), _) => world.object(&p.name)?.aabb().0[2] - options.gap,
            (None, None, _) => 0.0,
        };
        let ctx = Context {
            world,
            placed: self.placed.clone(),
            height,
            level,
            supports: self.supports.iter().map(|(_, e)| *e).collect(),
            gap: options.gap,
            surface_tolerance: options.surface_tolerance,
            grasp_height: options.grasp_height,
        };
        let (region, bounded_by) = region_of(constraints, &ctx)?;
        let mut grid = Grid::new(&region, options.resolution)?;
        let mut factors: Vec<(&Constraint, Grid)> = Vec::new();
        for c in constraints.iter().filter(|c| c.is_factor()) {
            factors.push((c, generators::evaluate(c, &ctx, &grid)?));
        }
        grid = grid.filled(1.0);
        for (_, f) in &factors {
            grid.multiply(f);
        }
        if grid.nonzero() == 0 {
            return Err(zero_product(&factors, &grid, &bounded_by));
        }
        let z = match &self.placed {
            Some(_) => height + options.gap - self.base,
            None => height,
        };
        Ok(Product {
            grid,
            factors,
            bounded_by,
            z,
            height,
        })
    }
}

/// The levels' products summed on one grid over all of them, and the z of each cell's level
/// (the levels' cells do not overlap: each cell lies flat at one height).
fn combine(levels: &[Product]) -> Result<(Grid, Vec<f64>), CostmapError> {
    let region = levels
        .iter()
        .map(|p| p.grid.region())
        .reduce(|a, b| a.union(&b))
        .expect("one level at least");
    let mut grid = Grid::new(&region, levels[0].grid.resolution())?;
    let mut z = vec![f64::NAN; grid.len()];
    for p in levels {
        for j in 0..grid.ny() {
            for i in 0..grid.nx() {
                let (x, y) = grid.center(i, j);
                let v = p.grid.value_at(x, y);
                if v > 0.0 {
                    let k = j * grid.nx() + i;
                    grid.values_mut()[k] += v;
                    z[k] = p.z;
                }
            }
        }
    }
    Ok((grid, z))
}

/// The grid's region: the overlap of the bounded constraints, or the scene's outline;
/// and what bounded it (`the overlap of on counter and reachable by left arm of pr2`).
fn region_of(constraints: &[Constraint], ctx: &Context) -> Result<(Region, String), CostmapError> {
    let mut bounded: Vec<(&Constraint, Region)> = Vec::new();
    for c in constraints {
        if let Some(r) = generators::bounds(c, ctx)? {
            bounded.push((c, r));
        }
    }
    let Some(first) = bounded.first() else {
        let outline = scene_outline(ctx.world).ok_or_else(|| {
            CostmapError::EmptyRegion(
                "the world is empty and no constraint bounds the plane: add (region x0 y0 x1 y1)"
                    .to_string(),
            )
        })?;
        return Ok((outline, "the scene's outline".to_string()));
    };
    let region = bounded
        .iter()
        .skip(1)
        .fold(first.1, |a, (_, r)| a.intersect(r));
    if region.is_empty() {
        return Err(CostmapError::EmptyRegion(format!(
            "the constraints cover no common area: {}",
            bounded
                .iter()
                .map(|(c, r)| format!("{} covers {}", c.describe(), r.describe()))
                .collect::<Vec<_>>()
                .join("; ")
        )));
    }
    let names: Vec<String> = bounded.iter().map(|(c, _)| c.describe()).collect();
    let by = match names.len() {
        1 => format!("the bounds of {}", names[0]),
        _ => format!("the overlap of {}", names.join(" and ")),
    };
    Ok((region, by))
}

/// The plane outline of everything in the world.
pub fn scene_outline(w: &World) -> Option<Region> {
    (0..w.objects().count())
        .map(|i| {
            let (lo, hi) = w.entity_aabb(Entity::Object(i));
            Region::new(lo[0], lo[1], hi[0], hi[1])
        })
        .reduce(|a, b| a.union(&b))
        .filter(|r| !r.is_empty())
}

/// The error for a product that is zero everywhere: one factor zero on its own, else the
/// first pair whose product vanishes, else all of them.
fn zero_product(factors: &[(&Constraint, Grid)], grid: &Grid, bounded_by: &str) -> CostmapError {
    let region = grid.region().describe();
    if factors.is_empty() {
        return CostmapError::ZeroProduct {
            constraints: "the costmap".to_string(),
            detail: "; it has no cells".to_string(),
        };
    }
    if let Some((d, _)) = factors.iter().find(|(_, f)| f.nonzero() == 0) {
        return CostmapError::ZeroProduct {
            constraints: d.describe(),
            detail: format!("; it is zero everywhere in {region}, {bounded_by}"),
        };
    }
    for a in 0..factors.len() {
        for b in a + 1..factors.len() {
            let overlap = factors[a]
                .1
                .values()
                .iter()
                .zip(factors[b].1.values())
                .any(|(x, y)| x * y > 0.0);
            if !overlap {
                return CostmapError::ZeroProduct {
                    constraints: format!(
                        "{} × {}",
                        factors[a].0.describe(),
                        factors[b].0.describe()
                    ),
                    detail: format!(
                        "; {} covers {}; {} covers {}",
                        factors[a].0.describe(),
                        cover(&factors[a].1),
                        factors[b].0.describe(),
                        cover(&factors[b].1)
                    ),
                };
            }
        }
    }
    CostmapError::ZeroProduct {
        constraints: factors
            .iter()
            .map(|(c, _)| c.describe())
            .collect::<Vec<_>>()
            .join(" × "),
        detail: "; every two of them overlap, but not all together".to_string(),
    }
}

/// The rectangle of a grid's cells > 0, for messages.
fn cover(g: &Grid) -> String {
    let mut r: Option<Region> = None;
    for j in 0..g.ny() {
        for i in 0..g.nx() {
            if g.get(i, j) > 0.0 {
                let (x, y) = g.corner(i, j);
                let c = Region::new(x, y, x + g.resolution(), y + g.resolution());
                r = Some(r.map_or(c, |a| a.union(&c)));
            }
        }
    }
    r.map_or("nothing".to_string(), |r| r.describe())
}
