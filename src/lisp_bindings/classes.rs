//! Object knowledge in `spatula/world`: `object-classes`, `define-object-class`,
//! `define-link-class`, `classes-of`, `class?`, `is-a?`, `links-of-class`, `class-property`.

use steel::rvals::SteelVal;

use super::convert::{
    datum, datum_value, error, fail, make_list, name, string, symbols, world, Native, SResult,
};
use super::world::world_value;
use crate::robot::Datum;
use crate::world::classes_entry;

fn object_classes(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    Ok(datum_value(&w.catalog().classes().to_datum()))
}

fn define_object_class(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the class name", &a[1])?;
    let items: Vec<Datum> = a[2..]
        .iter()
        .map(|v| datum(fname, v))
        .collect::<SResult<_>>()?;
    let (parents, properties) = classes_entry(&n, &items).map_err(fail(fname))?;
    let classes = w
        .catalog()
        .classes()
        .define(&n, parents, properties)
        .map_err(fail(fname))?;
    world_value(w.with_classes(classes))
}

fn define_link_class(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let pattern = string(
        fname,
        "the link name pattern (a string like \"*_drawer_main\")",
        &a[1],
    )?;
    let class = name(fname, "the class", &a[2])?;
    let classes = w
        .catalog()
        .classes()
        .name_links(&pattern, &class)
        .map_err(fail(fname))?;
    world_value(w.with_classes(classes))
}

/// The classes of a thing in the world, or of a class by name.
fn classes_of_name(fname: &str, a: &[SteelVal]) -> SResult<Vec<String>> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the thing or class", &a[1])?;
    let classes = w.catalog().classes();
    if w.resolve(&n).is_ok() {
        return w.classes_of(&n).map_err(fail(fname));
    }
    if classes.class(&n).is_some() || w.catalog().contains(&n) {
        return Ok(classes.ancestors(&n));
    }
    Err(error(format!(
        "{fname}: `{n}` is neither a thing in the world nor a class; things: {}; classes: {}",
        w.names().join(", "),
        classes.names().join(", ")
    )))
}

fn classes_of(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(symbols(&classes_of_name(fname, a)?))
}

fn is_class(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let n = name(fname, "the class", &a[1])?;
    Ok(SteelVal::BoolV(
        w.catalog().classes().class(&n).is_some() || w.catalog().contains(&n),
    ))
}

fn is_a(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let class = name(fname, "the class", &a[2])?;
    let w = world(fname, &a[0])?;
    if w.catalog().classes().class(&class).is_none() && !w.catalog().contains(&class) {
        return Err(error(format!(
            "{fname}: no class `{class}`; known: {}",
            w.catalog().classes().names().join(", ")
        )));
    }
    Ok(SteelVal::BoolV(classes_of_name(fname, a)?.contains(&class)))
}

fn links_of_class(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let class = name(fname, "the class", &a[1])?;
    Ok(symbols(&w.links_of_class(&class)))
}

fn class_property(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let key = name(fname, "the key", &a[2])?;
    if !crate::world::CLASS_KEYS.contains(&key.as_str()) {
        return Err(error(format!(
            "{fname}: no property `{key}`; a class says {}",
            crate::world::CLASS_KEYS.join(", ")
        )));
    }
    let classes = w.catalog().classes();
    let found = classes_of_name(fname, a)?
        .first()
        .and_then(|c| classes.property(c, &key).map(<[Datum]>::to_vec));
    Ok(match found {
        Some(values) => make_list(values.iter().map(datum_value).collect()),
        None => SteelVal::BoolV(false),
    })
}

/// The class functions of `spatula/world`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!("object-classes", "world", object_classes),
    native!(
        "define-object-class",
        "world name . entries",
        define_object_class
    ),
    native!(
        "define-link-class",
        "world pattern class",
        define_link_class
    ),
    native!("classes-of", "world thing", classes_of),
    native!("class?", "world name", is_class),
    native!("is-a?", "world thing class", is_a),
    native!("links-of-class", "world class", links_of_class),
    native!("class-property", "world thing key", class_property),
];
