//! The written form of a description, read with every name and value checked against the
//! robot's model, and written back:
//!
//! ```text
//! (robot-description
//!   (base mobile)                                  ; or fixed
//!   (arm right (base torso_lift_link) (tool r_gripper_tool_frame)
//!        (approach x) (up z)                       ; TCP axes: x, -x ... -z or (x y z)
//!        (gripper (r_gripper_l_finger_joint 0.548 0.0))   ; (joint open closed) ...
//!        (grasps side top))                        ; side top front back left right
//!   (camera (link wide_stereo_optical_frame) (convention optical))   ; or x-forward
//!   (torso torso_lift_joint)
//!   (head head_pan_joint head_tilt_joint)
//!   (park (torso_lift_joint 0.0) (r_shoulder_pan_joint -1.712)))
//! ```
//!
//! `(tool link ((x y z) (qx qy qz qw)))` puts the tool centre point at that pose in the tool
//! link (a gripper without a fingertip frame). An external camera: `(camera (pose ((x y z) (qx qy qz qw))) (fov 1.0) (width 320)
//! (height 240))`, the pose of its optical frame (z forward, x right, y down) in the world;
//! `fov` (horizontal, radians), `width` and `height` may also follow `(link ...)`.

use super::{Base, CameraMount, Convention, Datum, Description, Lens};
use crate::geometry::Pose;
use crate::robot::error::RobotError;
use crate::robot::grasp::GraspKind;
use crate::robot::model::Model;
use crate::robot::{Arm, Axis, GripperJoint};

const CLAUSES: &str = "(base ...), (arm ...), (camera ...), (torso ...), (head ...), (park ...)";
const ARM_CLAUSES: &str = "(base link), (tool link), (approach axis), (up axis), (gripper (joint open closed) ...), (grasps ...)";

pub fn read(d: &Datum, model: &Model, robot: &str) -> Result<Description, RobotError> {
    let r = Reader { model, robot };
    let clauses = match d.head() {
        Some(("robot-description", rest)) => rest,
        _ => d.items().ok_or_else(|| {
            r.bad(format!(
                "a robot description is a list of clauses, (robot-description {CLAUSES}), got {d}"
            ))
        })?,
    };
    let mut out = Description::empty();
    let mut base = None;
    for c in clauses {
        let (head, rest) = c.head().ok_or_else(|| {
            r.bad(format!(
                "`{c}` is not a clause; a description has {CLAUSES}"
            ))
        })?;
        match head {
            "base" => {
                base = Some(match one_symbol(rest) {
                    Some("mobile") => Base::Mobile,
                    Some("fixed") => Base::Fixed,
                    _ => {
                        return Err(r.bad(format!("{c}: the base is (base mobile) or (base fixed)")))
                    }
                })
            }
            "arm" => {
                let arm = r.arm(c, rest)?;
                if out.arms.iter().any(|a| a.name == arm.name) {
                    return Err(r.bad(format!("two arms are named `{}`", arm.name)));
                }
                out.arms.push(arm);
            }
            "camera" => {
                if out.camera.is_some() {
                    return Err(
                        r.bad("two (camera ...) clauses; a robot sees through one camera".into())
                    );
                }
                out.camera = Some(r.camera(c, rest)?);
            }
            "torso" => out.torso = r.joints(c, rest)?,
            "head" => out.head = r.joints(c, rest)?,
            "park" => {
                for p in rest {
                    let (j, v) = match p.items() {
                        Some([j, v]) => (j, v),
                        _ => return Err(r.bad(format!("(park ...): `{p}` is not (joint value)"))),
                    };
                    let k = r.joint(j, "(park ...)")?;
                    let v = v.number().ok_or_else(|| {
                        r.bad(format!("(park ...): `{p}`: the value must be a number"))
                    })?;
                    model
                        .check_value(k, v)
                        .map_err(|e| r.bad(format!("(park ...): {e}")))?;
                    out.park.push((k, v));
                }
            }
            other => {
                return Err(r.bad(format!(
                    "unknown clause ({other} ...); a description has {CLAUSES}"
                )))
            }
        }
    }
    out.arms.sort_by(|a, b| a.name.cmp(&b.name));
    out.base = base.unwrap_or(if out.arms.is_empty() {
        Base::Fixed
    } else {
        Base::Mobile
    });
    for a in &out.arms {
        for &k in out.torso.iter().chain(&out.head) {
            if a.joints.contains(&k) || a.gripper.iter().any(|g| g.joint == k) {
                return Err(r.bad(format!(
                    "joint `{}` is in arm `{}` and also a torso or head joint",
                    model.joints()[k].name,
                    a.name
                )));
            }
        }
    }
    Ok(out)
}

pub fn write(d: &Description, model: &Model) -> Datum {
    let link = |i: usize| Datum::sym(&model.links()[i].name);
    let joint = |k: usize| Datum::sym(&model.joints()[k].name);
    let mut items = vec![Datum::form("base", [Datum::sym(d.base.name())])];
    for a in &d.arms {
        let mut arm = vec![
            Datum::sym(&a.name),
            Datum::form("base", [link(a.base)]),
            if a.tcp == Pose::identity() {
                Datum::form("tool", [link(a.tool)])
            } else {
                Datum::form("tool", [link(a.tool), pose_datum(&a.tcp)])
            },
            Datum::form("approach", [axis_datum(a.approach)]),
            Datum::form("up", [axis_datum(a.up)]),
        ];
        if !a.gripper.is_empty() {
            arm.push(Datum::form(
                "gripper",
                a.gripper.iter().map(|g| {
                    Datum::List(vec![
                        joint(g.joint),
                        Datum::Number(g.open),
                        Datum::Number(g.closed),
                    ])
                }),
            ));
        }
        arm.push(Datum::form(
            "grasps",
            a.grasps.iter().map(|g| Datum::sym(g.name())),
        ));
        items.push(Datum::form("arm", arm));
    }
    match &d.camera {
        Some(CameraMount::Link {
            link: l,
            convention,
            lens,
        }) => {
            let mut c = vec![
                Datum::form("link", [link(*l)]),
                Datum::form("convention", [Datum::sym(convention.name())]),
            ];
            c.extend(lens_data(lens));
            items.push(Datum::form("camera", c));
        }
        Some(CameraMount::External { pose, lens }) => {
            let mut c = vec![Datum::form("pose", [pose_datum(pose)])];
            c.extend(lens_data(lens));
            items.push(Datum::form("camera", c));
        }
        None => {}
    }
    if !d.torso.is_empty() {
        items.push(Datum::form("torso", d.torso.iter().map(|&k| joint(k))));
    }
    if !d.head.is_empty() {
        items.push(Datum::form("head", d.head.iter().map(|&k| joint(k))));
    }
    if !d.park.is_empty() {
        items.push(Datum::form(
            "park",
            d.park
                .iter()
                .map(|&(k, v)| Datum::List(vec![joint(k), Datum::Number(v)])),
        ));
    }
    Datum::form("robot-description", items)
}

fn pose_datum(p: &Pose) -> Datum {
    let [x, y, z] = p.xyz();
    Datum::List(vec![
        Datum::List(vec![Datum::Number(x), Datum::Number(y), Datum::Number(z)]),
        Datum::List(p.quaternion().iter().map(|v| Datum::Number(*v)).collect()),
    ])
}

fn lens_data(lens: &Option<Lens>) -> Vec<Datum> {
    match lens {
        Some(l) => vec![
            Datum::form("fov", [Datum::Number(l.hfov)]),
            Datum::form("width", [Datum::Number(l.width as f64)]),
            Datum::form("height", [Datum::Number(l.height as f64)]),
        ],
        None => Vec::new(),
    }
}

/// `x`, `-x`, ... `-z` for the six principal axes, else `(x y z)`.
fn axis_datum(a: Axis) -> Datum {
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        for sign in [1.0, -1.0] {
            let mut unit = [0.0; 3];
            unit[k] = sign;
            if a.iter().zip(unit).all(|(x, y)| (x - y).abs() < 1e-12) {
                return Datum::sym(&format!("{}{name}", if sign > 0.0 { "" } else { "-" }));
            }
        }
    }
    Datum::List(a.iter().map(|v| Datum::Number(*v)).collect())
}

fn one_symbol(rest: &[Datum]) -> Option<&str> {
    match rest {
        [d] => d.symbol(),
        _ => None,
    }
}

struct Reader<'a> {
    model: &'a Model,
    robot: &'a str,
}

impl Reader<'_> {
    fn bad(&self, reason: String) -> RobotError {
        RobotError::BadRequest(format!(
            "the description of robot `{}` (URDF `{}`): {reason}",
            self.robot,
            self.model.name()
        ))
    }

    fn link(&self, d: &Datum, clause: &str) -> Result<usize, RobotError> {
        let name = d
            .symbol()
            .ok_or_else(|| self.bad(format!("{clause}: `{d}` is not a link name")))?;
        self.model.link(name).map_err(|e| match e {
            RobotError::UnknownLink { name, close, .. } => self.bad(format!(
                "{clause}: no link `{name}`{}",
                if close.is_empty() {
                    String::new()
                } else {
                    format!("; did you mean {}?", close.join(", "))
                }
            )),
            e => e,
        })
    }

    fn joint(&self, d: &Datum, clause: &str) -> Result<usize, RobotError> {
        let name = d
            .symbol()
            .ok_or_else(|| self.bad(format!("{clause}: `{d}` is not a joint name")))?;
        self.model.joint(name).map_err(|e| match e {
            RobotError::UnknownJoint { name, close, .. } => self.bad(format!(
                "{clause}: no movable joint `{name}`{}",
                if close.is_empty() {
                    String::new()
                } else {
                    format!("; did you mean {}?", close.join(", "))
                }
            )),
            e => e,
        })
    }

    fn joints(&self, c: &Datum, rest: &[Datum]) -> Result<Vec<usize>, RobotError> {
        let head = c.head().map_or("", |h| h.0);
        rest.iter()
            .map(|j| self.joint(j, &format!("({head} ...)")))
            .collect()
    }

    fn axis(&self, rest: &[Datum], clause: &str) -> Result<Axis, RobotError> {
        let bad = || {
            self.bad(format!(
                "({clause} ...): an axis is x, -x, y, -y, z, -z or a direction (x y z) in the tool frame"
            ))
        };
        match rest {
            [Datum::Symbol(s)] => {
                // `x` or `-x` (Steel reads `+x` as two tokens; `+x` is accepted in files).
                let (sign, rest) = match s.strip_prefix('-') {
                    Some(r) => (-1.0, r),
                    None => (1.0, s.strip_prefix('+').unwrap_or(s)),
                };
                let k = match rest {
                    "x" => 0,
                    "y" => 1,
                    "z" => 2,
                    _ => return Err(bad()),
                };
                let mut a = [0.0; 3];
                a[k] = sign;
                Ok(a)
            }
            [Datum::List(v)] if v.len() == 3 => {
                let mut a = [0.0; 3];
                for (k, x) in v.iter().enumerate() {
                    a[k] = x.number().ok_or_else(bad)?;
                }
                Ok(a)
            }
            _ => Err(bad()),
        }
    }

    fn arm(&self, c: &Datum, rest: &[Datum]) -> Result<Arm, RobotError> {
        let (name, clauses) = match rest.split_first() {
            Some((n, more)) if n.symbol().is_some() => (n.symbol().unwrap_or_default(), more),
            _ => {
                return Err(self.bad(format!(
                    "{c}: an arm starts with its name, (arm right (base ...) (tool ...) ...)"
                )))
            }
        };
        let here = |what: &str| format!("arm `{name}`: {what}");
        let mut base = None;
        let mut tool = None;
        let mut tcp = Pose::identity();
        let mut approach = [1.0, 0.0, 0.0];
        let mut up = [0.0, 0.0, 1.0];
        let mut gripper = Vec::new();
        let mut grasps = None;
        for k in clauses {
            let (head, args) = k.head().ok_or_else(|| {
                self.bad(here(&format!(
                    "`{k}` is not a clause; an arm has {ARM_CLAUSES}"
                )))
            })?;
            match (head, args) {
                ("base", [l]) => base = Some(self.link(l, &here("(base ...)"))?),
                ("tool", [l]) => tool = Some(self.link(l, &here("(tool ...)"))?),
                ("tool", [l, p]) => {
                    tool = Some(self.link(l, &here("(tool ...)"))?);
                    tcp = self.pose(p, &here("(tool link tcp-pose)"))?;
                }
                ("approach", a) => approach = self.axis(a, &here("approach"))?,
                ("up", a) => up = self.axis(a, &here("up"))?,
                ("gripper", joints) => {
                    for g in joints {
                        let (j, open, closed) = match g.items() {
                            Some([j, o, c]) => (j, o, c),
                            _ => {
                                return Err(self.bad(here(&format!(
                                    "(gripper ...): `{g}` is not (joint open closed)"
                                ))))
                            }
                        };
                        let joint = self.joint(j, &here("(gripper ...)"))?;
                        let value = |d: &Datum, what: &str| -> Result<f64, RobotError> {
                            let v = d.number().ok_or_else(|| {
                                self.bad(here(&format!("(gripper ...): the {what} value of `{j}` must be a number, got {d}")))
                            })?;
                            self.model.check_value(joint, v).map_err(|e| {
                                self.bad(here(&format!("(gripper ...): {what}: {e}")))
                            })?;
                            Ok(v)
                        };
                        gripper.push(GripperJoint {
                            joint,
                            open: value(open, "open")?,
                            closed: value(closed, "closed")?,
                        });
                    }
                }
                ("grasps", kinds) => {
                    let mut out = Vec::new();
                    for g in kinds {
                        let kind = g.symbol().and_then(GraspKind::parse).ok_or_else(|| {
                            let known: Vec<&str> =
                                GraspKind::ALL.iter().map(|k| k.name()).collect();
                            self.bad(here(&format!(
                                "unknown grasp `{g}`; known: {}",
                                known.join(", ")
                            )))
                        })?;
                        if !out.contains(&kind) {
                            out.push(kind);
                        }
                    }
                    if out.is_empty() {
                        return Err(self.bad(here(
                            "(grasps) names no grasp; give at least one, e.g. (grasps side top)",
                        )));
                    }
                    grasps = Some(out);
                }
                _ => {
                    return Err(self.bad(here(&format!(
                        "`{k}` is not a clause; an arm has {ARM_CLAUSES}"
                    ))))
                }
            }
        }
        let base = base.ok_or_else(|| self.bad(here("it needs (base link)")))?;
        let tool = tool.ok_or_else(|| self.bad(here("it needs (tool link)")))?;
        let mut arm = Arm::between(self.model, name, base, tool)
            .and_then(|a| a.with_axes(approach, up))
            .map_err(|e| self.bad(e.to_string()))?;
        if let Some(g) = gripper.iter().find(|g| arm.joints.contains(&g.joint)) {
            return Err(self.bad(here(&format!(
                "gripper joint `{}` moves the arm itself (it is between the base and the tool)",
                self.model.joints()[g.joint].name
            ))));
        }
        arm.gripper = gripper;
        arm.tcp = tcp;
        if let Some(g) = grasps {
            arm.grasps = g;
        }
        Ok(arm)
    }

    fn camera(&self, c: &Datum, rest: &[Datum]) -> Result<CameraMount, RobotError> {
        let mut link = None;
        let mut convention = Convention::Optical;
        let mut pose = None;
        let (mut hfov, mut width, mut height) = (None, None, None);
        for k in rest {
            let (head, args) = k.head().ok_or_else(|| {
                self.bad(format!("{c}: a camera has (link name) [(convention optical)] or (pose ((x y z) (qx qy qz qw))), and optionally (fov rad) (width px) (height px)"))
            })?;
            match (head, args) {
                ("link", [l]) => link = Some(self.link(l, "(camera (link ...))")?),
                ("convention", [v]) => {
                    convention = match v.symbol() {
                        Some("optical") => Convention::Optical,
                        Some("x-forward") => Convention::XForward,
                        _ => return Err(self.bad(format!("(camera (convention {v})): the convention is optical (z forward, ROS's *_optical_frame) or x-forward"))),
                    }
                }
                ("pose", [p]) => pose = Some(self.pose(p, "(camera (pose ...))")?),
                ("fov", [v]) => hfov = Some(self.number(v, "(camera (fov ...))")?),
                ("width", [v]) => width = Some(self.pixels(v, "width")?),
                ("height", [v]) => height = Some(self.pixels(v, "height")?),
                _ => return Err(self.bad(format!("(camera ...): unknown `{k}`; known: (link name), (convention optical|x-forward), (pose ((x y z) (qx qy qz qw))), (fov rad), (width px), (height px)"))),
            }
        }
        let lens = if hfov.is_some() || width.is_some() || height.is_some() {
            let l = Lens {
                hfov: hfov.unwrap_or(58f64.to_radians()),
                width: width.unwrap_or(160),
                height: height.unwrap_or(120),
            };
            if !(l.hfov > 0.0 && l.hfov < std::f64::consts::PI) {
                return Err(self.bad(format!(
                    "(camera (fov {})): the horizontal field of view is between 0 and pi radians (1.012 = 58 degrees)",
                    l.hfov
                )));
            }
            Some(l)
        } else {
            None
        };
        match (link, pose) {
            (Some(link), None) => Ok(CameraMount::Link { link, convention, lens }),
            (None, Some(pose)) => Ok(CameraMount::External { pose, lens }),
            (Some(_), Some(_)) => Err(self.bad("(camera ...) has both (link ...) and (pose ...); a camera on the robot names its link, one on a tripod its world pose".into())),
            (None, None) => Err(self.bad("(camera ...) needs (link name) for a camera on the robot or (pose ((x y z) (qx qy qz qw))) for one in the world".into())),
        }
    }

    fn number(&self, d: &Datum, clause: &str) -> Result<f64, RobotError> {
        d.number()
            .ok_or_else(|| self.bad(format!("{clause}: `{d}` is not a number")))
    }

    fn pixels(&self, d: &Datum, what: &str) -> Result<u32, RobotError> {
        match d.number() {
            Some(v) if v.fract() == 0.0 && (1.0..=8192.0).contains(&v) => Ok(v as u32),
            _ => Err(self.bad(format!(
                "(camera ({what} {d})): the {what} is a whole number of pixels, 1 to 8192"
            ))),
        }
    }

    fn pose(&self, d: &Datum, clause: &str) -> Result<Pose, RobotError> {
        let bad = || {
            self.bad(format!(
                "{clause}: `{d}` is not a pose; a pose is ((x y z) (qx qy qz qw)), metres and a quaternion"
            ))
        };
        let (t, q) = match d.items() {
            Some([t, q]) => (t.items().ok_or_else(bad)?, q.items().ok_or_else(bad)?),
            _ => return Err(bad()),
        };
        if t.len() != 3 || q.len() != 4 {
            return Err(bad());
        }
        let num = |x: &Datum| x.number().ok_or_else(bad);
        let xyz = [num(&t[0])?, num(&t[1])?, num(&t[2])?];
        let quat = [num(&q[0])?, num(&q[1])?, num(&q[2])?, num(&q[3])?];
        Pose::try_new(xyz, quat).map_err(|e| self.bad(format!("{clause}: {e}")))
    }
}
