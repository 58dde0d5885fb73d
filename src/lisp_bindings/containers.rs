//! Containers in `spatula/robot`: `containers`, `container-info`, `inside?`, `contents`,
//! `opening-target`.

use steel::rvals::SteelVal;

use super::convert::{fail, make_list, name, symbol, world, Native, SResult};
use crate::containers::{self, Container};

/// `(name (object env) (class c) (joint j) (opener l) (handle h) (travel closed open) (inside (lo) (hi))
/// (floors (z room) ...))`: what spatula knows of a container, as data.
fn container_value(c: &Container) -> SteelVal {
    let opt = |key: &str, v: &Option<String>| {
        make_list(vec![
            symbol(key),
            v.as_deref().map_or(SteelVal::BoolV(false), symbol),
        ])
    };
    let nums = |v: &[f64]| make_list(v.iter().map(|x| SteelVal::NumV(*x)).collect());
    make_list(vec![
        symbol(&c.name),
        make_list(vec![symbol("object"), symbol(&c.object)]),
        make_list(vec![symbol("class"), symbol(&c.class)]),
        opt("joint", &c.joint),
        opt("opener", &c.opener),
        opt("handle", &c.handle),
        match c.travel {
            Some((closed, open)) => make_list(vec![
                symbol("travel"),
                SteelVal::NumV(closed),
                SteelVal::NumV(open),
            ]),
            None => make_list(vec![symbol("travel"), SteelVal::BoolV(false)]),
        },
        make_list(vec![
            symbol("inside"),
            nums(&c.inside.lo),
            nums(&c.inside.hi),
        ]),
        make_list(
            std::iter::once(symbol("floors"))
                .chain(c.inside.floors.iter().map(|&(z, r)| nums(&[z, r])))
                .collect(),
        ),
    ])
}

fn containers_of(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let env = name(fname, "the environment", &a[1])?;
    let all = containers::containers(&w, &env).map_err(fail(fname))?;
    Ok(make_list(all.iter().map(container_value).collect()))
}

fn container_info(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let link = name(fname, "the container", &a[1])?;
    let c = containers::container(&w, &link).map_err(fail(fname))?;
    Ok(container_value(&c))
}

fn is_inside(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let o = name(fname, "the object", &a[1])?;
    let link = name(fname, "the container", &a[2])?;
    let c = containers::container(&w, &link).map_err(fail(fname))?;
    Ok(SteelVal::BoolV(
        containers::is_inside(&w, &o, &c).map_err(fail(fname))?,
    ))
}

fn contents(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let link = name(fname, "the container", &a[1])?;
    let c = containers::container(&w, &link).map_err(fail(fname))?;
    let names = containers::contents(&w, &c).map_err(fail(fname))?;
    Ok(make_list(names.iter().map(|n| symbol(n)).collect()))
}

/// `(opening-target world container [how])`: the joint value that opens `container` `how`
/// far from closed (metres or radians; all the way when left out or `#f`).
fn opening_target(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let w = world(fname, &a[0])?;
    let link = name(fname, "the container", &a[1])?;
    let how = match a.get(2) {
        None | Some(SteelVal::BoolV(false)) => None,
        Some(v) => Some(super::convert::finite(
            fname,
            "how far to open it (metres or radians, or #f: all the way)",
            v,
        )?),
    };
    let c = containers::container(&w, &link).map_err(fail(fname))?;
    Ok(SteelVal::NumV(c.target(how).map_err(fail(fname))?))
}

/// The container functions of `spatula/robot`: Scheme name, parameters, the Rust function.
pub(super) const FUNCTIONS: &[Native] = &[
    native!("containers", "world environment", containers_of),
    native!("container-info", "world container", container_info),
    native!("inside?", "world object container", is_inside),
    native!("contents", "world container", contents),
    native!("opening-target", "world container [how]", opening_target),
];
