//! `<visual>` and `<collision>` elements: their origin, shape and colour.

use roxmltree::Node;

use super::{Fail, Geometry, Part, Reader, Warnings, GEOMETRIES, PLANE_SIZE, PLANE_THICKNESS};
use crate::geometry::Pose;

impl<'a, 'input> Reader<'a, 'input> {
    /// A `<visual>` or `<collision>`; `None` for a zero-size primitive (dropped, with a
    /// warning).
    pub(super) fn part(
        &self,
        n: Node<'a, 'input>,
        link: &str,
        warnings: &mut Warnings,
    ) -> Result<Option<Part>, Fail> {
        let line = self.line(n);
        let kind = n.tag_name().name();
        let Some(g) = self.shape_node(n, link, warnings) else {
            return Err(format!(
                "line {line}: link `{link}`: <{kind}> has no geometry; give <box>, <cylinder>, <sphere> or <mesh> inside <geometry>"
            ));
        };
        let mut origin = self.origin(n, warnings)?;
        let positive = |v: f64| v > 0.0;
        let geometry = match g.tag_name().name() {
            "box" => {
                let size = self.vector::<3>(g, "size", warnings)?.ok_or_else(|| {
                    format!(
                        "line {}: link `{link}`: <box> needs size=\"x y z\"",
                        self.line(g)
                    )
                })?;
                if !size.iter().all(|&s| positive(s)) {
                    return Ok(self.dropped(link, kind, line, &format!("box {size:?}"), warnings));
                }
                Geometry::Box(size)
            }
            "cylinder" | "capsule" => {
                let radius = self.number(g, "radius", warnings)?.unwrap_or(0.0);
                let length = self.number(g, "length", warnings)?.unwrap_or(0.0);
                let cylinder = g.tag_name().name() == "cylinder";
                if !(positive(radius) && (positive(length) || (!cylinder && length == 0.0))) {
                    return Ok(self.dropped(
                        link,
                        kind,
                        line,
                        &format!("{} radius {radius} length {length}", g.tag_name().name()),
                        warnings,
                    ));
                }
                if cylinder {
                    Geometry::Cylinder { radius, length }
                } else if length == 0.0 {
                    Geometry::Sphere(radius)
                } else {
                    Geometry::Capsule { radius, length }
                }
            }
            "sphere" => {
                let radius = self.number(g, "radius", warnings)?.unwrap_or(0.0);
                if !positive(radius) {
                    return Ok(self.dropped(
                        link,
                        kind,
                        line,
                        &format!("sphere radius {radius}"),
                        warnings,
                    ));
                }
                Geometry::Sphere(radius)
            }
            "mesh" => match self.mesh(g, link, warnings)? {
                Ok(mesh) => mesh,
                Err(what) => return Ok(self.dropped(link, kind, line, &what, warnings)),
            },
            "plane" => {
                let (slab, under) = self.plane(g, link, warnings)?;
                origin = origin.compose(&under);
                slab
            }
            other => {
                let msg = format!(
                    "line {}: link `{link}`: unknown geometry <{other}>; known: box, cylinder, sphere, capsule, mesh, plane",
                    self.line(g)
                );
                if kind == "collision" {
                    return Err(msg);
                }
                warnings.push(format!("{msg}; that visual is not drawn"));
                return Ok(None);
            }
        };
        Ok(Some(Part {
            line,
            origin,
            geometry,
            rgba: None,
        }))
    }

    /// The shape element of a <visual> or <collision>: the first known geometry inside its
    /// <geometry> (or its first element), the others warned about.
    fn shape_node(
        &self,
        n: Node<'a, 'input>,
        link: &str,
        warnings: &mut Warnings,
    ) -> Option<Node<'a, 'input>> {
        let shapes: Vec<Node> = self
            .child(n, "geometry")
            .map(|g| g.children().filter(|c| c.is_element()).collect())
            .unwrap_or_default();
        let g = shapes
            .iter()
            .find(|c| GEOMETRIES.contains(&c.tag_name().name()))
            .or(shapes.first())
            .copied();
        for extra in shapes.iter().filter(|c| Some(**c) != g) {
            warnings.group(
                "elements inside <geometry> besides its shape, ignored",
                format!(
                    "<{}> in link `{link}` (line {})",
                    extra.tag_name().name(),
                    self.line(*extra)
                ),
            );
        }
        g
    }

    /// A <mesh>: its file and scale; `Ok(Err(what))` for a scale that flattens it (the part
    /// is dropped with a warning).
    fn mesh(
        &self,
        g: Node<'a, 'input>,
        link: &str,
        warnings: &mut Warnings,
    ) -> Result<Result<Geometry, String>, Fail> {
        let filename = g
            .attribute("filename")
            .map(str::trim)
            .filter(|f| !f.is_empty())
            .ok_or_else(|| {
                format!(
                    "line {}: link `{link}`: <mesh> needs a filename",
                    self.line(g)
                )
            })?
            .to_string();
        let scale = match g.attribute("scale").map(|s| s.split_whitespace().count()) {
            Some(1) => {
                let s = self.number(g, "scale", warnings)?.unwrap_or(1.0);
                warnings.group(
                    "a one-number mesh scale taken as the same in x, y and z",
                    format!("link `{link}` (line {})", self.line(g)),
                );
                [s; 3]
            }
            _ => self.vector::<3>(g, "scale", warnings)?.unwrap_or([1.0; 3]),
        };
        if !scale.iter().all(|&s| s != 0.0) {
            return Ok(Err(format!("mesh scale {scale:?}")));
        }
        Ok(Ok(Geometry::Mesh { filename, scale }))
    }

    /// PyBullet's infinite <plane>: a slab whose top is the plane (normal +z of the
    /// geometry's frame; another normal turns the slab), and the pose of the slab in the
    /// geometry's frame.
    fn plane(
        &self,
        g: Node<'a, 'input>,
        link: &str,
        warnings: &mut Warnings,
    ) -> Result<(Geometry, Pose), Fail> {
        let normal = self
            .vector::<3>(g, "normal", warnings)?
            .unwrap_or([0.0, 0.0, 1.0]);
        let turn = nalgebra::UnitQuaternion::rotation_between(
            &nalgebra::Vector3::z(),
            &nalgebra::Vector3::from(normal),
        )
        .unwrap_or_else(|| {
            nalgebra::UnitQuaternion::from_axis_angle(
                &nalgebra::Vector3::x_axis(),
                std::f64::consts::PI,
            )
        });
        let down = Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(0.0, 0.0, -PLANE_THICKNESS / 2.0),
            nalgebra::UnitQuaternion::identity(),
        ));
        let turned = Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::identity(),
            turn,
        ));
        warnings.group(
            "an infinite <plane> became a 200 m square slab 1 m thick under the plane",
            format!("link `{link}` (line {})", self.line(g)),
        );
        Ok((
            Geometry::Box([PLANE_SIZE, PLANE_SIZE, PLANE_THICKNESS]),
            turned.compose(&down),
        ))
    }

    pub(super) fn dropped(
        &self,
        link: &str,
        kind: &str,
        line: u32,
        what: &str,
        warnings: &mut Warnings,
    ) -> Option<Part> {
        warnings.group(
            "zero-size shapes dropped",
            format!("link `{link}` <{kind}> {what} (line {line})"),
        );
        None
    }
}
