//! Collision geometry of objects.
//!
//! A [`Shape`] is one piece of an object's collision geometry: a [`Geometry`] (what it is,
//! in metres) placed at a local pose in the object's frame. Conventions follow URDF, not
//! rapier: cylinders, capsules and frustums run along the local **z** axis and are centred
//! on the local origin. The parry shape used for collision is built once, when the shape
//! is made, and shared by every world that holds the object.

use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use parry3d::mass_properties::MassProperties;
use parry3d::math::{Pose as PPose, Vector as PVec};
use parry3d::shape::SharedShape;

use super::{GeometryError, Pose};

/// Number of points on each rim of a frustum's convex hull.
const FRUSTUM_SEGMENTS: usize = 32;

/// What a collision shape is. All lengths in metres; all must be positive and finite.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A box with full side lengths `size = [x, y, z]`, centred on the origin.
    Box {
        /// Full side lengths along local x, y, z (metres).
        size: [f64; 3],
    },
    /// A cylinder along local z, centred on the origin.
    Cylinder {
        /// Radius (metres).
        radius: f64,
        /// Full height along z (metres).
        height: f64,
    },
    /// A sphere centred on the origin.
    Sphere {
        /// Radius (metres).
        radius: f64,
    },
    /// A capsule along local z: a cylinder of `length` capped by two half spheres, so its
    /// full extent along z is `length + 2 * radius`.
    Capsule {
        /// Radius (metres).
        radius: f64,
        /// Length of the cylindrical part (metres).
        length: f64,
    },
    /// A truncated cone along local z, centred on the origin (bowls, cups, buckets).
    Frustum {
        /// Radius of the bottom rim at z = -height/2 (metres).
        bottom_radius: f64,
        /// Radius of the top rim at z = +height/2 (metres).
        top_radius: f64,
        /// Full height (metres).
        height: f64,
    },
    /// The convex hull of a point cloud (a mesh file read as its hull).
    ConvexHull {
        /// Points in the shape's frame (metres); a [`Shape`] keeps only the hull's
        /// vertices.
        points: Arc<[[f64; 3]]>,
        /// File the points were read from, if any.
        source: Option<PathBuf>,
    },
    /// A triangle mesh (exact, for static objects such as counters and shelves).
    TriMesh {
        /// Vertices in the shape's frame (metres).
        vertices: Arc<[[f64; 3]]>,
        /// Triangles as vertex indices.
        triangles: Arc<[[u32; 3]]>,
        /// File the mesh was read from, if any.
        source: Option<PathBuf>,
    },
}

impl Geometry {
    /// Checks dimensions and builds the parry shape plus the local correction that turns
    /// parry's y-axis primitives onto our z axis.
    fn build(&self) -> Result<(SharedShape, PPose), GeometryError> {
        let pos = |what: &str, v: f64| -> Result<f32, GeometryError> {
            if v.is_finite() && v > 0.0 {
                Ok(v as f32)
            } else {
                Err(GeometryError::BadShape(format!(
                    "{what} is {v}; it must be a positive finite length in metres"
                )))
            }
        };
        let y_to_z = PPose::from_rotation(glam::Quat::from_rotation_x(std::f32::consts::FRAC_PI_2));
        Ok(match self {
            Geometry::Box { size } => {
                let hx = pos("box x size", size[0])? / 2.0;
                let hy = pos("box y size", size[1])? / 2.0;
                let hz = pos("box z size", size[2])? / 2.0;
                (SharedShape::cuboid(hx, hy, hz), PPose::IDENTITY)
            }
            Geometry::Cylinder { radius, height } => {
                let r = pos("cylinder radius", *radius)?;
                let h = pos("cylinder height", *height)?;
                (SharedShape::cylinder(h / 2.0, r), y_to_z)
            }
            Geometry::Sphere { radius } => (
                SharedShape::ball(pos("sphere radius", *radius)?),
                PPose::IDENTITY,
            ),
            Geometry::Capsule { radius, length } => {
                let r = pos("capsule radius", *radius)?;
                let l = pos("capsule length", *length)?;
                (SharedShape::capsule_z(l / 2.0, r), PPose::IDENTITY)
            }
            Geometry::Frustum {
                bottom_radius,
                top_radius,
                height,
            } => {
                let rb = pos("frustum bottom radius", *bottom_radius)?;
                let rt = pos("frustum top radius", *top_radius)?;
                let h = pos("frustum height", *height)?;
                let mut pts = Vec::with_capacity(2 * FRUSTUM_SEGMENTS);
                for i in 0..FRUSTUM_SEGMENTS {
                    let a = i as f32 / FRUSTUM_SEGMENTS as f32 * std::f32::consts::TAU;
                    pts.push(PVec::new(rb * a.cos(), rb * a.sin(), -h / 2.0));
                    pts.push(PVec::new(rt * a.cos(), rt * a.sin(), h / 2.0));
                }
                let hull = SharedShape::convex_hull(&pts).ok_or_else(|| {
                    GeometryError::BadShape("frustum hull could not be built".to_string())
                })?;
                (hull, PPose::IDENTITY)
            }
            Geometry::ConvexHull { points, source } => {
                let pts: Vec<PVec> = points
                    .iter()
                    .map(|p| PVec::new(p[0] as f32, p[1] as f32, p[2] as f32))
                    .collect();
                check_finite_points(&pts, source)?;
                let degenerate = || {
                    GeometryError::BadShape(format!(
                        "the convex hull of {} points{} is degenerate (flat or a single point); give a solid mesh",
                        pts.len(),
                        describe_source(source)
                    ))
                };
                let hull = SharedShape::convex_hull(&pts).ok_or_else(degenerate)?;
                // parry builds a "hull" of coplanar points too: it has no volume, and a
                // body of no volume has no inertia.
                let ext = hull.compute_local_aabb().extents();
                let size = ext.x.max(ext.y).max(ext.z);
                if hull.mass_properties(1.0).mass() <= 1e-6 * size * size * size {
                    return Err(degenerate());
                }
                (hull, PPose::IDENTITY)
            }
            Geometry::TriMesh {
                vertices,
                triangles,
                ..
            } => {
                self.check_trimesh()?;
                (trimesh(f32_points(vertices), triangles), PPose::IDENTITY)
            }
        })
    }

    /// For a triangle mesh, the checks `build` makes, without building it.
    fn check_trimesh(&self) -> Result<(), GeometryError> {
        if let Geometry::TriMesh {
            vertices,
            triangles,
            source,
        } = self
        {
            let verts = f32_points(vertices);
            check_finite_points(&verts, source)?;
            if triangles.is_empty() {
                return Err(GeometryError::BadShape(format!(
                    "triangle mesh{} has no triangles",
                    describe_source(source)
                )));
            }
            if let Some(t) = triangles
                .iter()
                .find(|t| t.iter().any(|&i| i as usize >= verts.len()))
            {
                return Err(GeometryError::BadShape(format!(
                    "triangle {t:?}{} names a vertex past the {} vertices",
                    describe_source(source),
                    verts.len()
                )));
            }
        }
        Ok(())
    }

    /// A short Scheme-like description, e.g. `(cylinder 0.04 0.1)`.
    pub fn describe(&self) -> String {
        match self {
            Geometry::Box { size } => format!("(box {} {} {})", size[0], size[1], size[2]),
            Geometry::Cylinder { radius, height } => format!("(cylinder {radius} {height})"),
            Geometry::Sphere { radius } => format!("(sphere {radius})"),
            Geometry::Capsule { radius, length } => format!("(capsule {radius} {length})"),
            Geometry::Frustum {
                bottom_radius,
                top_radius,
                height,
            } => format!("(frustum {bottom_radius} {top_radius} {height})"),
            Geometry::ConvexHull { points, source } => match source {
                Some(p) => format!("(convex-mesh {:?})", p.display().to_string()),
                None => format!("(convex-hull {} points)", points.len()),
            },
            Geometry::TriMesh {
                triangles, source, ..
            } => match source {
                Some(p) => format!("(triangle-mesh {:?})", p.display().to_string()),
                None => format!("(triangle-mesh {} triangles)", triangles.len()),
            },
        }
    }
}

fn describe_source(source: &Option<PathBuf>) -> String {
    match source {
        Some(p) => format!(" from {}", p.display()),
        None => String::new(),
    }
}

fn check_finite_points(pts: &[PVec], source: &Option<PathBuf>) -> Result<(), GeometryError> {
    if pts.is_empty() {
        return Err(GeometryError::BadShape(format!(
            "mesh{} has no vertices",
            describe_source(source)
        )));
    }
    if let Some(p) = pts.iter().find(|p| !p.is_finite()) {
        return Err(GeometryError::BadShape(format!(
            "mesh{} has a non-finite vertex {p:?}",
            describe_source(source)
        )));
    }
    Ok(())
}

/// Points in parry's `f32`.
fn f32_points(points: &[[f64; 3]]) -> Vec<PVec> {
    points
        .iter()
        .map(|p| PVec::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect()
}

/// parry's triangle mesh of checked data (vertices finite, triangles present and naming
/// vertices that exist: all parry's default construction can refuse).
fn trimesh(vertices: Vec<PVec>, triangles: &[[u32; 3]]) -> SharedShape {
    SharedShape::trimesh(vertices, triangles.to_vec())
        .expect("checked triangle data makes a triangle mesh")
}

/// One piece of an object's collision geometry, at a local pose in the object frame.
#[derive(Clone)]
pub struct Shape {
    geometry: Geometry,
    local: Pose,
    /// The parry shape; for a triangle mesh built on first use (its BVH is most of reading
    /// a large visual mesh, and most visual meshes of a robot are never rendered).
    collider: Arc<OnceLock<SharedShape>>,
    /// `local` combined with the y-to-z correction, in parry's f32 types.
    collider_local: PPose,
    /// Mass properties at density 1, computed when first asked for and shared.
    unit_mass: Arc<OnceLock<MassProperties>>,
}

impl std::fmt::Debug for Shape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shape")
            .field("geometry", &self.geometry)
            .field("local", &self.local)
            .finish()
    }
}

impl PartialEq for Shape {
    fn eq(&self, other: &Self) -> bool {
        self.geometry == other.geometry && self.local == other.local
    }
}

impl Shape {
    /// A shape at the object's origin. Fails on non-positive or non-finite dimensions and
    /// on empty or degenerate meshes.
    pub fn new(geometry: Geometry) -> Result<Self, GeometryError> {
        Shape::at(geometry, Pose::identity())
    }

    /// A shape at `local`, a pose in the object's frame.
    pub fn at(geometry: Geometry, local: Pose) -> Result<Self, GeometryError> {
        let collider = Arc::new(OnceLock::new());
        let (geometry, correction) = if let Geometry::TriMesh { .. } = &geometry {
            geometry.check_trimesh()?;
            (geometry, PPose::IDENTITY)
        } else {
            let (built, correction) = geometry.build()?;
            let geometry = hull_vertices_only(geometry, &built);
            let _ = collider.set(built);
            (geometry, correction)
        };
        let collider_local = to_parry_pose(&local) * correction;
        Ok(Shape {
            geometry,
            local,
            collider,
            collider_local,
            unit_mass: Arc::default(),
        })
    }

    /// The same geometry at another local pose (the parry shape is shared, not rebuilt).
    pub fn placed(&self, local: Pose) -> Shape {
        let correction = to_parry_pose(&self.local).inverse() * self.collider_local;
        Shape {
            geometry: self.geometry.clone(),
            local,
            collider: self.collider.clone(),
            collider_local: to_parry_pose(&local) * correction,
            unit_mass: self.unit_mass.clone(),
        }
    }

    /// What the shape is.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// Where the shape sits in the object's frame.
    pub fn local_pose(&self) -> &Pose {
        &self.local
    }

    /// The parry shape (shared; cheap to clone).
    pub fn collider(&self) -> &SharedShape {
        self.collider.get_or_init(|| {
            self.geometry
                .build()
                .expect("the geometry was checked when the shape was made")
                .0
        })
    }

    /// The collider's mass properties for a mass of `mass` kilograms, in the collider's
    /// frame. Computed once per shape (for a mesh hull, a sum over its tetrahedra that
    /// rapier would otherwise repeat for every stability check).
    pub fn mass_properties(&self, mass: f32) -> MassProperties {
        let mut m = *self.unit_mass();
        m.set_mass(mass, true);
        m
    }

    fn unit_mass(&self) -> &MassProperties {
        self.unit_mass
            .get_or_init(|| self.collider().mass_properties(1.0))
    }

    /// Pose of the parry shape in the object frame (includes the z-axis correction).
    pub fn collider_local(&self) -> &PPose {
        &self.collider_local
    }

    /// Volume in cubic metres (used to share an object's mass among its shapes).
    pub fn volume(&self) -> f64 {
        self.unit_mass().mass() as f64
    }

    /// Axis-aligned bounds in the frame of `object_pose`'s parent (the world), as
    /// `(min, max)` corners in metres, computed in `f64`: exact for boxes, cylinders,
    /// spheres, capsules and meshes, and for frustums up to their 32-sided hull.
    pub fn aabb(&self, object_pose: &Pose) -> ([f64; 3], [f64; 3]) {
        let pose = object_pose.isometry() * self.local.isometry();
        let centre = pose.translation.vector;
        let rot = pose.rotation.to_rotation_matrix();
        let m = rot.matrix();
        let axis_z = m.column(2).into_owned();
        // Half extents along world x, y, z of a shape symmetric about its centre.
        let symmetric = |half: [f64; 3]| -> ([f64; 3], [f64; 3]) {
            let mut lo = [0.0; 3];
            let mut hi = [0.0; 3];
            for i in 0..3 {
                let e: f64 = (0..3).map(|j| m[(i, j)].abs() * half[j]).sum();
                lo[i] = centre[i] - e;
                hi[i] = centre[i] + e;
            }
            (lo, hi)
        };
        // Bounds of a disc of radius r centred at c with normal axis_z.
        let disc = |c: nalgebra::Vector3<f64>, r: f64| -> ([f64; 3], [f64; 3]) {
            let mut lo = [0.0; 3];
            let mut hi = [0.0; 3];
            for i in 0..3 {
                let e = r * (1.0 - axis_z[i] * axis_z[i]).max(0.0).sqrt();
                lo[i] = c[i] - e;
                hi[i] = c[i] + e;
            }
            (lo, hi)
        };
        let union = |a: ([f64; 3], [f64; 3]), b: ([f64; 3], [f64; 3])| {
            let mut lo = a.0;
            let mut hi = a.1;
            for i in 0..3 {
                lo[i] = lo[i].min(b.0[i]);
                hi[i] = hi[i].max(b.1[i]);
            }
            (lo, hi)
        };
        match &self.geometry {
            Geometry::Box { size } => symmetric([size[0] / 2.0, size[1] / 2.0, size[2] / 2.0]),
            Geometry::Sphere { radius } => {
                let r = *radius;
                (
                    [centre.x - r, centre.y - r, centre.z - r],
                    [centre.x + r, centre.y + r, centre.z + r],
                )
            }
            Geometry::Cylinder { radius, height } => union(
                disc(centre - axis_z * (height / 2.0), *radius),
                disc(centre + axis_z * (height / 2.0), *radius),
            ),
            Geometry::Frustum {
                bottom_radius,
                top_radius,
                height,
            } => union(
                disc(centre - axis_z * (height / 2.0), *bottom_radius),
                disc(centre + axis_z * (height / 2.0), *top_radius),
            ),
            Geometry::Capsule { radius, length } => {
                let r = *radius;
                let a = centre - axis_z * (length / 2.0);
                let b = centre + axis_z * (length / 2.0);
                (
                    [a.x.min(b.x) - r, a.y.min(b.y) - r, a.z.min(b.z) - r],
                    [a.x.max(b.x) + r, a.y.max(b.y) + r, a.z.max(b.z) + r],
                )
            }
            Geometry::ConvexHull { points, .. } => points_aabb(&pose, points),
            Geometry::TriMesh { vertices, .. } => points_aabb(&pose, vertices),
        }
    }
}

/// A convex hull keeps only the input points that are vertices of its hull, each once: a
/// mesh read as its hull lists every vertex of every triangle, and bounds, pictures and
/// copies need only the hull. The points kept are the original `f64` ones.
fn hull_vertices_only(geometry: Geometry, collider: &SharedShape) -> Geometry {
    let Geometry::ConvexHull { points, source } = geometry else {
        return geometry;
    };
    let Some(hull) = collider.as_convex_polyhedron() else {
        return Geometry::ConvexHull { points, source };
    };
    let key = |p: [f32; 3]| p.map(f32::to_bits);
    let mut wanted: std::collections::HashSet<[u32; 3]> =
        hull.points().iter().map(|v| key([v.x, v.y, v.z])).collect();
    let kept: Vec<[f64; 3]> = points
        .iter()
        .filter(|p| wanted.remove(&key(p.map(|c| c as f32))))
        .copied()
        .collect();
    if kept.len() == points.len() || !wanted.is_empty() {
        // Nothing to drop, or the hull's vertices are not input points (never expected):
        // keep the input as it was.
        return Geometry::ConvexHull { points, source };
    }
    Geometry::ConvexHull {
        points: Arc::from(kept),
        source,
    }
}

fn points_aabb(pose: &nalgebra::Isometry3<f64>, points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        let q = pose.transform_point(&nalgebra::Point3::new(p[0], p[1], p[2]));
        for i in 0..3 {
            lo[i] = lo[i].min(q[i]);
            hi[i] = hi[i].max(q[i]);
        }
    }
    (lo, hi)
}

/// Converts our f64 pose into parry's f32 pose.
pub fn to_parry_pose(p: &Pose) -> PPose {
    let [x, y, z] = p.xyz();
    let [qx, qy, qz, qw] = p.quaternion();
    PPose::from_parts(
        PVec::new(x as f32, y as f32, z as f32),
        glam::Quat::from_xyzw(qx as f32, qy as f32, qz as f32, qw as f32).normalize(),
    )
}

/// Converts parry's f32 pose back into ours.
pub fn from_parry_pose(p: &PPose) -> Pose {
    let t = p.translation;
    let q = p.rotation;
    Pose::try_new(
        [t.x as f64, t.y as f64, t.z as f64],
        [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
    )
    .unwrap_or_default()
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn a_hull_keeps_only_its_vertices_exactly() {
        // A cube's corners, each listed three times as in a triangle soup, plus its centre
        // and a point on a face: only the eight corners are vertices.
        let mut pts = Vec::new();
        for k in 0..8 {
            let c = [
                (k & 1) as f64 * 0.1 + 0.012_345_678_9,
                ((k >> 1) & 1) as f64 * 0.2,
                ((k >> 2) & 1) as f64 * 0.3,
            ];
            pts.extend([c, c, c]);
        }
        pts.push([0.06, 0.1, 0.15]);
        pts.push([0.06, 0.1, 0.0]);
        let s = Shape::new(Geometry::ConvexHull {
            points: Arc::from(pts.clone()),
            source: None,
        })
        .unwrap();
        let Geometry::ConvexHull { points, .. } = s.geometry() else {
            panic!("still a hull");
        };
        assert_eq!(points.len(), 8);
        // The kept points are the f64 input, not their f32 roundings.
        assert!(points.iter().all(|p| pts.contains(p)));
        let (lo, hi) = s.aabb(&Pose::identity());
        assert_eq!(lo[0], 0.012_345_678_9);
        assert_eq!(hi, [0.1 + 0.012_345_678_9, 0.2, 0.3]);
    }

    #[test]
    fn cylinder_runs_along_z() {
        let s = Shape::new(Geometry::Cylinder {
            radius: 0.1,
            height: 1.0,
        })
        .unwrap();
        let (lo, hi) = s.aabb(&Pose::identity());
        assert!((hi[2] - 0.5).abs() < 1e-5 && (lo[2] + 0.5).abs() < 1e-5);
        assert!((hi[0] - 0.1).abs() < 1e-5);
    }

    #[test]
    fn rejects_bad_dimensions() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = Shape::new(Geometry::Sphere { radius: bad }).unwrap_err();
            assert!(e.to_string().contains("positive"), "{e}");
        }
        assert!(Shape::new(Geometry::ConvexHull {
            points: Arc::from(vec![]),
            source: None
        })
        .is_err());
    }

    #[test]
    fn frustum_volume_is_close_to_the_formula() {
        let s = Shape::new(Geometry::Frustum {
            bottom_radius: 0.05,
            top_radius: 0.08,
            height: 0.06,
        })
        .unwrap();
        let exact =
            std::f64::consts::PI * 0.06 / 3.0 * (0.05f64.powi(2) + 0.05 * 0.08 + 0.08f64.powi(2));
        assert!(
            (s.volume() - exact).abs() / exact < 0.02,
            "{} vs {exact}",
            s.volume()
        );
    }

    #[test]
    fn f64_bounds_match_parry_bounds() {
        let tilted = Pose::from_isometry(nalgebra::Isometry3::new(
            nalgebra::Vector3::new(0.3, -0.2, 0.9),
            nalgebra::Vector3::new(0.4, -0.3, 0.2),
        ));
        let shapes = [
            Geometry::Box {
                size: [0.3, 0.2, 0.1],
            },
            Geometry::Cylinder {
                radius: 0.05,
                height: 0.2,
            },
            Geometry::Sphere { radius: 0.07 },
            Geometry::Capsule {
                radius: 0.03,
                length: 0.1,
            },
        ];
        for g in shapes {
            let s = Shape::at(g.clone(), Pose::from_xyz(0.01, 0.02, 0.03)).unwrap();
            let (lo, hi) = s.aabb(&tilted);
            let bb = s
                .collider()
                .compute_aabb(&(to_parry_pose(&tilted) * *s.collider_local()));
            for i in 0..3 {
                assert!((lo[i] - bb.mins[i] as f64).abs() < 1e-5, "{g:?} min {i}");
                assert!((hi[i] - bb.maxs[i] as f64).abs() < 1e-5, "{g:?} max {i}");
            }
        }
    }

    #[test]
    fn placed_keeps_the_axis_correction() {
        let s = Shape::new(Geometry::Cylinder {
            radius: 0.1,
            height: 1.0,
        })
        .unwrap()
        .placed(Pose::from_xyz(0.0, 0.0, 0.5));
        let (lo, hi) = s.aabb(&Pose::identity());
        assert!(lo[2].abs() < 1e-5 && (hi[2] - 1.0).abs() < 1e-5);
    }
}
