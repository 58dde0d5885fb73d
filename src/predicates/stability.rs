//! `stable(W, O)` and `stable(W)`: does anything move when the scene is simulated briefly?

use super::PredicateError;
use crate::physics::{simulate, SimulationReport, StabilityParams, StopWhen};
use crate::world::{Entity, World};

fn checked(params: &StabilityParams) -> Result<(), PredicateError> {
    params.validate().map_err(PredicateError::BadParameter)
}

/// Is object `o` stable: does it stay within the thresholds over the horizon? Static objects
/// and links of articulated objects are always stable.
pub fn stable(w: &World, o: &str, params: &StabilityParams) -> Result<bool, PredicateError> {
    let i = match w.resolve(o)? {
        Entity::Object(i) => i,
        Entity::Link(..) => return Ok(true),
    };
    checked(params)?;
    if !w.objects().nth(i).is_some_and(|obj| obj.is_dynamic()) {
        return Ok(true);
    }
    Ok(!simulate(w, &[i], params, StopWhen::AnyWatchedMoved).moved(i))
}

/// The full simulation record behind `stable` for object `o`: how far everything in its
/// island moved and when. The simulation runs to the horizon or until all bodies sleep, so
/// every island object's motion is known.
pub fn stability_report(
    w: &World,
    o: &str,
    params: &StabilityParams,
) -> Result<SimulationReport, PredicateError> {
    let i = w.resolve(o)?.object();
    checked(params)?;
    Ok(simulate(w, &[i], params, StopWhen::AllDecided))
}

/// Every object that does not move when the whole world is simulated (static objects
/// included), in world order.
pub fn stable_objects(w: &World, params: &StabilityParams) -> Result<Vec<String>, PredicateError> {
    checked(params)?;
    let all: Vec<usize> = (0..w.len()).collect();
    let report = simulate(w, &all, params, StopWhen::AllDecided);
    Ok(w.objects()
        .enumerate()
        .filter(|(i, _)| !report.moved(*i))
        .map(|(_, o)| o.name().to_string())
        .collect())
}

/// Is the whole world stable: does no object move?
pub fn world_stable(w: &World, params: &StabilityParams) -> Result<bool, PredicateError> {
    checked(params)?;
    let all: Vec<usize> = (0..w.len()).collect();
    let report = simulate(w, &all, params, StopWhen::AnyWatchedMoved);
    Ok(report.motions.iter().all(|m| !m.moved))
}
