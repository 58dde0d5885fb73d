//! Inertia tensors computed from a link's geometry, for URDFs whose inertias are zero or
//! not physical.

use crate::geometry::{Pose, Shape};

/// Radius of the small sphere that stands for a link with mass and no geometry, metres.
const POINT_RADIUS: f64 = 0.01;

/// The inertia `[ixx, ixy, ixz, iyy, iyz, izz]` (kg m²) of `mass` kilograms spread over
/// `shapes` (link frame) by volume, about the point and axes of `origin` (the URDF's
/// inertial frame). Without shapes, a solid sphere of [`POINT_RADIUS`] at the origin.
pub fn from_shapes(shapes: &[&Shape], mass: f64, origin: &Pose) -> [f64; 6] {
    let volume: f64 = shapes.iter().map(|s| s.volume()).sum();
    if shapes.is_empty() || !(volume.is_finite() && volume > 0.0) {
        let i = 0.4 * mass * POINT_RADIUS * POINT_RADIUS;
        return [i, 0.0, 0.0, i, 0.0, i];
    }
    // The tensor about the link frame's origin, in link axes, summed over the shapes with
    // the parallel-axis theorem.
    let mut total = nalgebra::Matrix3::<f64>::zeros();
    let mut first = nalgebra::Vector3::<f64>::zeros();
    for s in shapes {
        let m = mass * s.volume() / volume;
        let mp = s.mass_properties(m as f32).transform_by(s.collider_local());
        let c = mp.local_com;
        let com = nalgebra::Vector3::new(c.x as f64, c.y as f64, c.z as f64);
        let i = mp.reconstruct_inertia_matrix();
        let about_com = nalgebra::Matrix3::from_fn(|r, k| i.col(k)[r] as f64);
        total += about_com + shift(m, &com);
        first += com * m;
    }
    // About the inertial origin: back to the centre of mass, then out to the origin.
    let com = first / mass;
    let o = origin.isometry();
    let at = o.translation.vector;
    let about_origin = total - shift(mass, &com) + shift(mass, &(com - at));
    let r = o.rotation.to_rotation_matrix();
    let i = r.matrix().transpose() * about_origin * r.matrix();
    [
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)],
    ]
}

/// The parallel-axis term of `mass` at offset `d`: `m (|d|² I - d dᵀ)`.
fn shift(mass: f64, d: &nalgebra::Vector3<f64>) -> nalgebra::Matrix3<f64> {
    (nalgebra::Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
}

/// True when the principal moments are positive and finite (the products are not
/// checked: many URDFs round them).
pub fn is_physical(inertia: &[f64; 6]) -> bool {
    [inertia[0], inertia[3], inertia[5]]
        .iter()
        .all(|v| v.is_finite() && *v > 0.0)
}

#[cfg(test)]
mod test {
    use super::*;
    use crate::geometry::Geometry;

    #[test]
    fn a_box_has_the_textbook_tensor() {
        let b = Shape::new(Geometry::Box {
            size: [0.2, 0.4, 0.6],
        })
        .unwrap();
        let i = from_shapes(&[&b], 3.0, &Pose::identity());
        let want = |a: f64, c: f64| 3.0 * (a * a + c * c) / 12.0;
        assert!((i[0] - want(0.4, 0.6)).abs() < 1e-6, "{i:?}");
        assert!((i[3] - want(0.2, 0.6)).abs() < 1e-6, "{i:?}");
        assert!((i[5] - want(0.2, 0.4)).abs() < 1e-6, "{i:?}");
        assert!(i[1].abs() < 1e-9 && i[2].abs() < 1e-9 && i[4].abs() < 1e-9);
    }

    #[test]
    fn an_offset_shape_adds_the_parallel_axis_term() {
        let s = Shape::at(
            Geometry::Sphere { radius: 0.1 },
            Pose::from_xyz(0.0, 0.0, 0.5),
        )
        .unwrap();
        let i = from_shapes(&[&s], 2.0, &Pose::identity());
        let own = 0.4 * 2.0 * 0.01;
        assert!((i[0] - (own + 2.0 * 0.25)).abs() < 1e-5, "{i:?}");
        assert!((i[5] - own).abs() < 1e-5, "{i:?}");
        // About the centre of mass it is the sphere's own.
        let at_com = from_shapes(&[&s], 2.0, &Pose::from_xyz(0.0, 0.0, 0.5));
        assert!((at_com[0] - own).abs() < 1e-5, "{at_com:?}");
        assert!(is_physical(&i) && !is_physical(&[0.0, 0.0, 0.0, 1.0, 0.0, 1.0]));
    }
}
