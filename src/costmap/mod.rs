//! Generative models (paper III-D): constraints compiled into grid distributions over the
//! plane, multiplied, normalised to sum 1 and sampled for candidate poses.
//!
//! A [`Costmap`] is built from [`Constraint`]s over a [`Grid`] of square cells (2.5 cm by
//! default, the paper's):
//!
//! | constraint | values |
//! |---|---|
//! | [`Constraint::On`] | 1 on a support's top surface seen from above (cells whose four corners lie within 1 cm of its top), shrunk so the placed object's footprint stays on it |
//! | [`Constraint::Inside`] | 1 on a container's floors inside its walls (a drawer's bottom, a fridge's shelves: see [`crate::containers`]), shrunk so the footprint stays inside; floors with too little room above them for the placed object left out |
//! | [`Constraint::Reachable`] | 1 on a ring around an arm's shoulder at the grasp height, optionally × a Gaussian around the robot |
//! | [`Constraint::Gaussian`] | `exp(-(dx²/σx² + dy²/σy²)/2)` around a point or an object, cut at 4σ |
//! | [`Constraint::VisibilityRange`] | 1 where the placed object's centre is in a camera's view and within a detection distance |
//! | [`Constraint::Occupancy`] | 0 where the placed object's footprint, padded, would overlap what stands there |
//! | [`Constraint::Spatial`] | `left-of` … `in-front-of`: the cosine between the direction from the reference and the frame's axis (0 behind it); `near`: falling linearly to 0 at a distance from the reference's outline; `far-from`: 0 within it |
//!
//! The grid covers the overlap of the bounded constraints' areas. Footprints come from the
//! placed object's bounding box: a rectangle when its orientation is known, the circle it
//! sweeps turning about its origin otherwise. `on` and `occupancy` are conservative at
//! the cell scale: every point of a kept cell keeps the whole footprint on the support
//! and clear of obstacles.
//!
//! Sampling draws a cell by binary search of the cumulative sums (O(log n)), a point
//! uniformly inside it, a height that puts the object's lowest point on the support's top
//! plus the placement gap, and an orientation (kept, fixed, random yaw or facing a point).
//!
//! [`PoseOnSampler`] is the paper's `randomPoseOn` without a grid: uniform over a
//! support's top surface by rejection.

mod check;
mod constraint;
mod error;
mod generators;
mod grid;
mod levels;
mod map;
mod picture;
mod raster;
mod surface;

pub use check::check as check_constraint;
pub use check::CostmapOptions;
pub use constraint::{Anchor, Constraint, Frame, Relation, ANY_ARM};
pub use error::CostmapError;
pub use generators::default_robot;
pub use grid::{Grid, Region, DEFAULT_RESOLUTION, MAX_CELLS};
pub use map::{scene_outline, Costmap, CostmapSampler};
pub use picture::{costmap_png, PictureOptions};
pub use raster::{dilate, mark_covered, part_triangles, top_heights, Footprint, Triangle};
pub use surface::{is_pose_on, PoseOnOptions, PoseOnSampler, TopSurface, YawMode};
