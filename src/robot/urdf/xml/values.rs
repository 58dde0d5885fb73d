//! Attribute values: numbers, vectors and origins, with PyBullet's habits tolerated and xacro's
//! `$(optenv ...)` leftovers read.

use roxmltree::Node;

use super::{Fail, Reader, Warnings};
use crate::geometry::Pose;

impl<'a, 'input> Reader<'a, 'input> {
    pub(super) fn origin(
        &self,
        n: Node<'a, 'input>,
        warnings: &mut Warnings,
    ) -> Result<Pose, Fail> {
        let Some(o) = self.child(n, "origin") else {
            return Ok(Pose::identity());
        };
        let [x, y, z] = self.vector::<3>(o, "xyz", warnings)?.unwrap_or([0.0; 3]);
        let [roll, pitch, yaw] = self.vector::<3>(o, "rpy", warnings)?.unwrap_or([0.0; 3]);
        let far = crate::geometry::MAX_COORDINATE;
        if [x, y, z].iter().any(|v| v.abs() > far) {
            return Err(format!(
                "line {}: origin xyz [{x}, {y}, {z}] lies more than {far} m away; is the file in another unit?",
                self.line(o)
            ));
        }
        Ok(Pose::from_isometry(nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(x, y, z),
            nalgebra::UnitQuaternion::from_euler_angles(roll, pitch, yaw),
        )))
    }

    /// The attribute's text with xacro's `$(optenv NAME default)` replaced by its value.
    pub(super) fn text(
        &self,
        n: Node<'a, 'input>,
        attr: &str,
        warnings: &mut Warnings,
    ) -> Result<Option<String>, Fail> {
        let Some(v) = n.attribute(attr) else {
            return Ok(None);
        };
        if !v.contains("$(") && !v.contains("${") {
            return Ok(Some(v.to_string()));
        }
        let line = self.line(n);
        let inner = v.trim();
        if let Some(body) = inner
            .strip_prefix("$(optenv")
            .and_then(|b| b.strip_suffix(')'))
        {
            let mut words = body.split_whitespace();
            if let Some(var) = words.next() {
                let default: Vec<&str> = words.collect();
                let set = std::env::var(var).ok().filter(|_| self.environment);
                let value = set.clone().unwrap_or_else(|| default.join(" "));
                warnings.push(format!(
                    "line {line}: {attr}=\"{v}\" is a xacro leftover; read as \"{value}\" ({})",
                    if set.is_some() {
                        format!("${var}")
                    } else {
                        "its default".to_string()
                    }
                ));
                return Ok(Some(value));
            }
        }
        Err(format!(
            "line {line}: {attr}=\"{v}\" is a xacro expression; run xacro on the file to make a URDF first"
        ))
    }

    /// A finite number attribute (surrounding whitespace allowed), `None` when absent.
    pub(super) fn number(
        &self,
        n: Node<'a, 'input>,
        attr: &str,
        warnings: &mut Warnings,
    ) -> Result<Option<f64>, Fail> {
        let Some(t) = self.text(n, attr, warnings)? else {
            return Ok(None);
        };
        let line = self.line(n);
        let tag = n.tag_name().name();
        self.word(t.trim(), line, tag, attr, &t, warnings).map(Some)
    }

    /// One number of an attribute: finite; a number with a stray tail (`-1.57.`) is read as
    /// the number, as PyBullet's `atof` does, with a warning.
    pub(super) fn word(
        &self,
        w: &str,
        line: u32,
        tag: &str,
        attr: &str,
        all: &str,
        warnings: &mut Warnings,
    ) -> Result<f64, Fail> {
        let v = match w.parse::<f64>() {
            Ok(v) => v,
            Err(_) => {
                let prefix = (1..w.len())
                    .rev()
                    .filter(|&k| w.is_char_boundary(k))
                    .find_map(|k| w[..k].parse::<f64>().ok().map(|v| (k, v)));
                match prefix {
                    Some((k, v)) if w[..k].chars().any(|c| c.is_ascii_digit()) => {
                        warnings.push(format!(
                            "line {line}: <{tag} {attr}=\"{all}\">: `{w}` read as {v} (the `{}` after it is ignored)",
                            &w[k..]
                        ));
                        v
                    }
                    _ => {
                        return Err(format!(
                            "line {line}: <{tag} {attr}=\"{all}\">: `{w}` is not a number"
                        ))
                    }
                }
            }
        };
        if !v.is_finite() {
            return Err(format!(
                "line {line}: <{tag} {attr}=\"{all}\">: {v} is not finite"
            ));
        }
        Ok(v)
    }

    /// `N` finite numbers separated by whitespace; more are tolerated (the first count).
    pub(super) fn vector<const N: usize>(
        &self,
        n: Node<'a, 'input>,
        attr: &str,
        warnings: &mut Warnings,
    ) -> Result<Option<[f64; N]>, Fail> {
        let Some(t) = self.text(n, attr, warnings)? else {
            return Ok(None);
        };
        let line = self.line(n);
        let tag = n.tag_name().name();
        let words: Vec<&str> = t
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|w| !w.is_empty())
            .collect();
        if t.contains(',') {
            warnings.push(format!(
                "line {line}: <{tag} {attr}=\"{t}\"> separates its numbers with commas; read as {}",
                words.join(" ")
            ));
        }
        if words.len() < N {
            return Err(format!(
                "line {line}: <{tag} {attr}=\"{t}\"> has {} number{}; it needs {N}",
                words.len(),
                if words.len() == 1 { "" } else { "s" }
            ));
        }
        if words.len() > N {
            warnings.push(format!(
                "line {line}: <{tag} {attr}=\"{t}\"> has {} numbers; the first {N} count",
                words.len()
            ));
        }
        let mut out = [0.0; N];
        for (k, w) in words.iter().take(N).enumerate() {
            out[k] = self.word(w, line, tag, attr, &t, warnings)?;
        }
        Ok(Some(out))
    }
}
