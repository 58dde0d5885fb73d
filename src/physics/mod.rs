//! Physics: collision scenes and stability simulation over world values (rapier/parry).
//!
//! Nothing here changes a world: scenes are derived values cached with the world, and
//! simulations run on private rapier copies.

mod collision;
pub mod overlap;
mod params;
pub mod rest;
mod stability;

pub use collision::{CollisionScene, ContactParams, ContactPoint};
pub use overlap::Overlap;
pub use params::{Judge, StabilityParams};
pub use rest::Rest;
pub use stability::{settled, simulate, ObjectMotion, SimulationReport, StopWhen};
