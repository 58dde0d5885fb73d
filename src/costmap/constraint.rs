//! The constraints a costmap is made of: what each says, and how it reads in a message.

use super::surface::YawMode;
use super::Region;
use crate::render::Camera;

/// The arm name that stands for "any arm": the union of every arm's ring.
pub const ANY_ARM: &str = "any";

/// A point of the plane or an object's centre.
#[derive(Clone, Debug, PartialEq)]
pub enum Anchor {
    /// `(x, y)`, metres.
    Point(f64, f64),
    /// The centre of an object's (or link's) bounding box.
    Object(String),
}

impl Anchor {
    fn describe(&self) -> String {
        match self {
            Anchor::Point(x, y) => format!("({x:.2} {y:.2})"),
            Anchor::Object(o) => o.clone(),
        }
    }
}

/// The frame that spatial relations are read in.
#[derive(Clone, Debug, PartialEq)]
pub enum Frame {
    /// The robot's base (the one object with arms when `None`; the world frame when
    /// there is none).
    Robot(Option<String>),
    /// The world frame.
    World,
}

/// A spatial relation to a reference object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// +y of the frame from the reference.
    LeftOf,
    /// −y of the frame.
    RightOf,
    /// +x of the frame: farther from the robot than the reference.
    Behind,
    /// −x of the frame: between the robot and the reference.
    InFrontOf,
    /// Within a distance of the reference's outline, preferring closer.
    Near,
    /// At least a distance from the reference's outline.
    FarFrom,
}

impl Relation {
    /// The Scheme name.
    pub fn name(self) -> &'static str {
        match self {
            Relation::LeftOf => "left-of",
            Relation::RightOf => "right-of",
            Relation::Behind => "behind",
            Relation::InFrontOf => "in-front-of",
            Relation::Near => "near",
            Relation::FarFrom => "far-from",
        }
    }

    /// Default distance of `near` (0.3 m) and `far-from` (0.5 m).
    pub fn default_distance(self) -> f64 {
        match self {
            Relation::FarFrom => 0.5,
            _ => 0.3,
        }
    }
}

/// One constraint of a costmap. Grid constraints multiply into the distribution;
/// [`Constraint::Placing`] and [`Constraint::Orientation`] say what is placed and how it
/// is turned; [`Constraint::Region`] bounds the grid.
#[derive(Clone, Debug, PartialEq)]
pub enum Constraint {
    /// The object the samples are poses for: their height puts its lowest point on the
    /// support, `on` shrinks by its footprint and `occupancy` pads it.
    Placing(String),
    /// Only this rectangle.
    Region(Region),
    /// The top surface of a support seen from above, shrunk (when `shrink` and an object
    /// is placed) so the object's footprint stays on it.
    On {
        /// The support: an object or a link.
        support: String,
        /// Keep the placed object's whole footprint on the surface (default true).
        shrink: bool,
    },
    /// The floors inside a container (a drawer's bottom, a fridge's shelves) seen from
    /// above, within its walls, shrunk so the placed object's footprint stays inside; a
    /// floor with less room above it than the object is tall is left out.
    Inside {
        /// The container: a link [`crate::containers::container`] accepts.
        container: String,
    },
    /// Where an arm's tool can reach at the placing height: a ring around the shoulder.
    Reachable {
        /// The robot.
        robot: String,
        /// Its arm, or `any` (the union of every arm's ring).
        arm: String,
        /// Inner radius as a fraction of the arm's reach (default 0.3).
        inner: f64,
        /// Outer radius as a fraction of the horizontal reach at that height (default
        /// 0.95: measured on the default kitchen, every sample was reachable by IK; at 1.0
        /// about 97 %).
        outer: f64,
        /// Weight by a Gaussian of this σ (metres) around the robot's base, preferring
        /// poses closer to the robot (default none).
        sigma: Option<f64>,
    },
    /// A Gaussian around a point or an object: `exp(-(dx²/σx² + dy²/σy²)/2)`, cut at 4σ.
    Gaussian {
        /// Its centre.
        center: Anchor,
        /// `(σx, σy)`, metres.
        sigma: (f64, f64),
    },
    /// Inside a camera's field of view (between its near and far planes) and within a
    /// detection distance of it, for the placed object's centre.
    VisibilityRange {
        /// The camera.
        camera: Camera,
        /// Largest distance from the camera, metres.
        max_distance: f64,
    },
    /// Zero where the placed object's footprint, grown by `padding`, would overlap what
    /// already stands there (anything but the object itself, the supports of `on` and
    /// `ignore`) within the object's height above the support.
    Occupancy {
        /// Clearance around the footprint, metres (default 0.02).
        padding: f64,
        /// Objects and links that do not count.
        ignore: Vec<String>,
    },
    /// A spatial relation to a reference object.
    Spatial {
        /// Which.
        relation: Relation,
        /// The reference object or link.
        reference: String,
        /// The frame directions are read in.
        frame: Frame,
        /// Distance of `near` and `far-from`, metres.
        distance: f64,
    },
    /// How samples are turned.
    Orientation(YawMode),
    /// Samples turned upright with their x axis towards a point or an object.
    Facing(Anchor),
}

impl Constraint {
    /// How the constraint reads in messages: `on counter`, `reachable by left arm of pr2`.
    pub fn describe(&self) -> String {
        match self {
            Constraint::Placing(o) => format!("placing {o}"),
            Constraint::Region(r) => format!("region {}", r.describe()),
            Constraint::On { support, shrink } => {
                if *shrink {
                    format!("on {support}")
                } else {
                    format!("on {support} (overhang allowed)")
                }
            }
            Constraint::Inside { container } => format!("inside {container}"),
            Constraint::Reachable { robot, arm, .. } => {
                if arm == ANY_ARM {
                    format!("reachable by an arm of {robot}")
                } else {
                    format!("reachable by {arm} arm of {robot}")
                }
            }
            Constraint::Gaussian { center, sigma } => {
                if (sigma.0 - sigma.1).abs() < 1e-12 {
                    format!("gaussian around {} (σ {:.2} m)", center.describe(), sigma.0)
                } else {
                    format!(
                        "gaussian around {} (σ {:.2} × {:.2} m)",
                        center.describe(),
                        sigma.0,
                        sigma.1
                    )
                }
            }
            Constraint::VisibilityRange {
                camera,
                max_distance,
            } => {
                let [x, y, z] = camera.pose.xyz();
                format!(
                    "visibility range {max_distance:.2} m of the camera at ({x:.2} {y:.2} {z:.2})"
                )
            }
            Constraint::Occupancy { padding, .. } => format!("occupancy (padding {padding:.3} m)"),
            Constraint::Spatial {
                relation,
                reference,
                distance,
                ..
            } => match relation {
                Relation::Near | Relation::FarFrom => format!(
                    "{} {reference} ({distance:.2} m)",
                    relation.name().replace('-', " ")
                ),
                _ => format!("{} {reference}", relation.name().replace('-', " ")),
            },
            Constraint::Orientation(y) => match y {
                YawMode::Keep => "keeping the orientation".to_string(),
                YawMode::Random => "random yaw".to_string(),
                YawMode::Fixed(a) => format!("yaw {a:.3}"),
                YawMode::Facing(x, y) => format!("facing ({x:.2} {y:.2})"),
            },
            Constraint::Facing(a) => format!("facing {}", a.describe()),
        }
    }

    /// The Scheme call that makes it: `(on 'counter)`, `(reachable 'pr2 'any 'inner 0.3
    /// 'outer 0.95)`; reading it back gives the same constraint.
    pub fn to_scheme(&self) -> String {
        let anchor = |a: &Anchor| match a {
            Anchor::Point(x, y) => format!("'({x} {y})"),
            Anchor::Object(o) => format!("'{o}"),
        };
        match self {
            Constraint::Placing(o) => format!("(placing '{o})"),
            Constraint::Region(r) => format!("(region {} {} {} {})", r.x.0, r.y.0, r.x.1, r.y.1),
            Constraint::On { support, shrink } => {
                if *shrink {
                    format!("(on '{support})")
                } else {
                    format!("(on '{support} 'shrink #f)")
                }
            }
            Constraint::Inside { container } => format!("(inside '{container})"),
            Constraint::Reachable {
                robot,
                arm,
                inner,
                outer,
                sigma,
            } => {
                let gaussian = sigma.map_or(String::new(), |s| format!(" 'gaussian {s}"));
                format!("(reachable '{robot} '{arm} 'inner {inner} 'outer {outer}{gaussian})")
            }
            Constraint::Gaussian { center, sigma } => {
                format!("(gaussian {} '({} {}))", anchor(center), sigma.0, sigma.1)
            }
            Constraint::VisibilityRange {
                camera,
                max_distance,
            } => {
                let [x, y, z] = camera.pose.xyz();
                let [qx, qy, qz, qw] = camera.pose.quaternion();
                let i = camera.intrinsics;
                format!(
                    "(visibility-range (make-camera '(({x} {y} {z}) ({qx} {qy} {qz} {qw})) 'hfov {} 'width {} 'height {} 'near {} 'far {}) {max_distance})",
                    i.hfov, i.width, i.height, i.near, i.far
                )
            }
            Constraint::Occupancy { padding, ignore } => {
                if ignore.is_empty() {
                    format!("(occupancy 'padding {padding})")
                } else {
                    format!(
                        "(occupancy 'padding {padding} 'ignore '({}))",
                        ignore.join(" ")
                    )
                }
            }
            Constraint::Spatial {
                relation,
                reference,
                frame,
                distance,
            } => match relation {
                Relation::Near | Relation::FarFrom => {
                    format!("({} '{reference} 'distance {distance})", relation.name())
                }
                _ => match frame {
                    Frame::World => format!("({} '{reference} 'frame 'world)", relation.name()),
                    Frame::Robot(Some(r)) => {
                        format!("({} '{reference} 'frame '{r})", relation.name())
                    }
                    Frame::Robot(None) => format!("({} '{reference})", relation.name()),
                },
            },
            Constraint::Orientation(y) => match y {
                YawMode::Keep => "(keep-orientation)".to_string(),
                YawMode::Random => "(random-yaw)".to_string(),
                YawMode::Fixed(a) => format!("(fixed-yaw {a})"),
                YawMode::Facing(x, y) => format!("(facing '({x} {y}))"),
            },
            Constraint::Facing(a) => format!("(facing {})", anchor(a)),
        }
    }

    /// True for the constraints that are a factor of the distribution.
    pub fn is_factor(&self) -> bool {
        !matches!(
            self,
            Constraint::Placing(_)
                | Constraint::Orientation(_)
                | Constraint::Facing(_)
                | Constraint::Region(_)
        )
    }
}
