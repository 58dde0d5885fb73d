//! Scheme module `spatula/logic`: the hot core of miniKanren in Rust — logic variables,
//! persistent integer maps (substitutions and constraint stores), walk, unify and the
//! naming of fresh variables for reification. `lib/mk.scm` builds the search, the
//! constraints and the answer format on top.
//!
//! Why in Rust: Steel 0.8.3's `hash-insert` copies the whole map (7 µs on a 40-entry
//! substitution), which made `run*` of appendo five times slower than a persistent map.
//!
//! Terms are Scheme values: logic variables ([`LVar`]), pairs and lists (taken apart as
//! car/cdr whether Steel stores them as a list or as a pair), and atoms compared with
//! `equal?` (so `1` and `1.0` differ, and worlds compare as values).

use std::cell::Cell;

use imbl::OrdMap;
use steel::gc::ShareableMut;
use steel::rvals::{Custom, CustomType, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{add_functions, cons, error, make_list, show, Native, SResult};

/// A logic variable: an identity and nothing else.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LVar(pub u64);

impl Custom for LVar {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!("#<var {}>", self.0)))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<LVar>()
            .is_some_and(|o| o.0 == self.0)
    }
}

/// A persistent map from integers (variable ids) to Scheme values.
#[derive(Clone, Debug, Default)]
pub struct IntMap(pub OrdMap<u64, SteelVal>);

impl Custom for IntMap {
    fn fmt(&self) -> Option<Result<String, std::fmt::Error>> {
        Some(Ok(format!("#<map {} entries>", self.0.len())))
    }

    fn equality_hint(&self, other: &dyn CustomType) -> bool {
        other
            .as_any_ref()
            .downcast_ref::<IntMap>()
            .is_some_and(|o| o.0 == self.0)
    }
}

thread_local! {
    static COUNTER: Cell<u64> = const { Cell::new(0) };
}

fn lvar(v: &SteelVal) -> Option<u64> {
    match v {
        SteelVal::Custom(c) => c.read().as_any_ref().downcast_ref::<LVar>().map(|x| x.0),
        _ => None,
    }
}

fn intmap(fname: &str, v: &SteelVal) -> SResult<OrdMap<u64, SteelVal>> {
    match v {
        SteelVal::Custom(c) => c
            .read()
            .as_any_ref()
            .downcast_ref::<IntMap>()
            .map(|m| m.0.clone()),
        _ => None,
    }
    .ok_or_else(|| error(format!("{fname}: expected a substitution, got {}", show(v))))
}

fn key(fname: &str, v: &SteelVal) -> SResult<u64> {
    match v {
        SteelVal::IntV(i) if *i >= 0 => Ok(*i as u64),
        other => lvar(other).ok_or_else(|| {
            error(format!(
                "{fname}: expected a variable or an id, got {}",
                show(other)
            ))
        }),
    }
}

/// Car and cdr of a non-empty list or a pair.
fn decompose(v: &SteelVal) -> Option<(SteelVal, SteelVal)> {
    match v {
        SteelVal::ListV(l) if !l.is_empty() => {
            let first = l.first()?.clone();
            let rest = l.rest().map(SteelVal::ListV).unwrap_or_else(empty_list);
            Some((first, rest))
        }
        SteelVal::Pair(p) => Some((p.car(), p.cdr())),
        _ => None,
    }
}

fn empty_list() -> SteelVal {
    make_list(Vec::new())
}

fn walk(mut u: SteelVal, s: &OrdMap<u64, SteelVal>) -> SteelVal {
    while let Some(id) = lvar(&u) {
        match s.get(&id) {
            Some(v) => u = v.clone(),
            None => break,
        }
    }
    u
}

fn walk_star(v: SteelVal, s: &OrdMap<u64, SteelVal>) -> SteelVal {
    let v = walk(v, s);
    match &v {
        SteelVal::ListV(l) => {
            if l.iter().any(needs_walk) {
                make_list(l.iter().map(|x| walk_star(x.clone(), s)).collect())
            } else {
                v
            }
        }
        SteelVal::Pair(p) => cons(walk_star(p.car(), s), walk_star(p.cdr(), s)),
        _ => v,
    }
}

/// Whether walk* could change `x` (it is or holds a variable).
fn needs_walk(x: &SteelVal) -> bool {
    match x {
        SteelVal::Custom(_) => lvar(x).is_some(),
        SteelVal::ListV(l) => l.iter().any(needs_walk),
        SteelVal::Pair(_) => true,
        _ => false,
    }
}

fn occurs(x: u64, v: &SteelVal, s: &OrdMap<u64, SteelVal>) -> bool {
    let v = walk(v.clone(), s);
    if let Some(id) = lvar(&v) {
        return id == x;
    }
    match &v {
        SteelVal::ListV(l) => l.iter().any(|y| occurs(x, y, s)),
        SteelVal::Pair(p) => occurs(x, p.car_ref(), s) || occurs(x, p.cdr_ref(), s),
        _ => false,
    }
}

/// Unifies `u` and `v` in `s`, recording each new association in `added` (in the order
/// faster-miniKanren makes them). `false` on failure.
fn unify(
    u: &SteelVal,
    v: &SteelVal,
    s: &mut OrdMap<u64, SteelVal>,
    added: &mut Vec<(u64, SteelVal)>,
) -> bool {
    let u = walk(u.clone(), s);
    let v = walk(v.clone(), s);
    match (lvar(&u), lvar(&v)) {
        (Some(a), Some(b)) => {
            if a == b {
                true
            } else if a > b {
                bind(a, v, s, added)
            } else {
                bind(b, u, s, added)
            }
        }
        (Some(a), None) => bind(a, v, s, added),
        (None, Some(b)) => bind(b, u, s, added),
        (None, None) => {
            if let (SteelVal::ListV(l1), SteelVal::ListV(l2)) = (&u, &v) {
                // Two proper lists: element by element, then the lengths.
                let mut i1 = l1.iter();
                let mut i2 = l2.iter();
                loop {
                    match (i1.next(), i2.next()) {
                        (Some(a), Some(b)) => {
                            if !unify(a, b, s, added) {
                                return false;
                            }
                        }
                        (None, None) => return true,
                        _ => return false,
                    }
                }
            }
            match (decompose(&u), decompose(&v)) {
                (Some((ua, ud)), Some((va, vd))) => {
                    unify(&ua, &va, s, added) && unify(&ud, &vd, s, added)
                }
                (None, None) => u == v,
                _ => false,
            }
        }
    }
}

fn bind(
    x: u64,
    v: SteelVal,
    s: &mut OrdMap<u64, SteelVal>,
    added: &mut Vec<(u64, SteelVal)>,
) -> bool {
    if occurs(x, &v, s) {
        return false;
    }
    s.insert(x, v.clone());
    added.push((x, v));
    true
}

fn var_value(id: u64) -> SResult<SteelVal> {
    LVar(id).into_steelval()
}

fn map_value(m: OrdMap<u64, SteelVal>) -> SResult<SteelVal> {
    IntMap(m).into_steelval()
}

/// Names every fresh variable of `v` (walked in `r`) `_.n`, n counting up from the size of
/// `r`, car before cdr.
fn reify_s(v: &SteelVal, r: &mut OrdMap<u64, SteelVal>) {
    let v = walk(v.clone(), r);
    if let Some(id) = lvar(&v) {
        let name = format!("_.{}", r.len());
        r.insert(id, SteelVal::SymbolV(name.into()));
        return;
    }
    match &v {
        SteelVal::ListV(l) => {
            for x in l.iter() {
                reify_s(x, r);
            }
        }
        SteelVal::Pair(p) => {
            reify_s(p.car_ref(), r);
            reify_s(p.cdr_ref(), r);
        }
        _ => {}
    }
}

/// The `spatula/logic` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/logic");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("%mk-var", "", mk_var),
    native!("%mk-var?", "value", is_mk_var),
    native!("%mk-var-id", "var", mk_var_id),
    native!("%mk-var-eq?", "var1 var2", is_mk_var_eq),
    native!("%mk-map", "", mk_map),
    native!("%mk-map-size", "map", mk_map_size),
    native!("%mk-map-ref", "map key default", mk_map_ref),
    native!("%mk-map-set", "map key value", mk_map_set),
    native!("%mk-walk", "term subst", mk_walk),
    native!("walk*", "term subst", walk_all),
    native!("%mk-occurs?", "var term subst", is_mk_occurs),
    native!("%mk-unify", "u v subst", mk_unify),
    native!("%mk-reify-s", "term subst", mk_reify_s),
];

fn mk_var(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    let id = COUNTER.with(|c| {
        let n = c.get() + 1;
        c.set(n);
        n
    });
    var_value(id)
}

fn is_mk_var(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(lvar(&a[0]).is_some()))
}

fn mk_var_id(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::IntV(key(fname, &a[0])? as isize))
}

fn is_mk_var_eq(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(matches!(
        (lvar(&a[0]), lvar(&a[1])),
        (Some(x), Some(y)) if x == y
    )))
}

fn mk_map(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    map_value(OrdMap::new())
}

fn mk_map_size(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::IntV(intmap(fname, &a[0])?.len() as isize))
}

fn mk_map_ref(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let m = intmap(fname, &a[0])?;
    let k = key(fname, &a[1])?;
    Ok(m.get(&k).cloned().unwrap_or_else(|| a[2].clone()))
}

fn mk_map_set(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let m = intmap(fname, &a[0])?;
    let k = key(fname, &a[1])?;
    map_value(m.update(k, a[2].clone()))
}

fn mk_walk(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(walk(a[0].clone(), &intmap(fname, &a[1])?))
}

fn walk_all(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(walk_star(a[0].clone(), &intmap(fname, &a[1])?))
}

fn is_mk_occurs(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let x = key(fname, &a[0])?;
    Ok(SteelVal::BoolV(occurs(x, &a[1], &intmap(fname, &a[2])?)))
}

/// (%mk-unify u v S) -> (S' . ((var . value) ...)) or #f
fn mk_unify(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let mut s = intmap(fname, &a[2])?;
    let mut added = Vec::new();
    if !unify(&a[0], &a[1], &mut s, &mut added) {
        return Ok(SteelVal::BoolV(false));
    }
    let assoc = added
        .into_iter()
        .map(|(x, v)| Ok(cons(var_value(x)?, v)))
        .collect::<SResult<Vec<_>>>()?;
    Ok(cons(map_value(s)?, make_list(assoc)))
}

fn mk_reify_s(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let mut r = intmap(fname, &a[1])?;
    reify_s(&a[0], &mut r);
    map_value(r)
}
