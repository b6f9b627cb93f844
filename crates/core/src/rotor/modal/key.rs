//! A mode's identity: its whirl, plane, family and order, and the name people read.

use super::*;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    Forward,
    Backward,
    Mixed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    Vertical,
    Longitudinal,
    Coupled,
}

impl Plane {
    fn word(self) -> &'static str {
        match self {
            Plane::Vertical => "vertical",
            Plane::Longitudinal => "longitudinal",
            Plane::Coupled => "coupled",
        }
    }
}

/// The kind of deflection a mode has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// The shaft bends; the disks follow.
    Bending,
    /// Most kinetic energy in the disks' tilting.
    DiskRocking,
}

/// A mode's identity: plane, family and order, as it is at standstill; at speed a
/// mode keeps the key of the standstill mode it grows out of. The order is the
/// mode's rank by frequency among the modes of its plane and family in one solve
/// (1 for the lowest), so no two modes of a solve share a key and the numbers grow
/// with frequency; the nodal points are reported beside it ([`Mode::nodal_points`]).
/// Code compares keys, never display names; the display name ("vertical bending 3")
/// is [`ModeKey`]'s `Display`, and `parse` reads it back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct ModeKey {
    pub plane: Plane,
    pub family: Family,
    pub order: u32,
}

impl ModeKey {
    pub const fn new(plane: Plane, family: Family, order: u32) -> Self {
        Self { plane, family, order }
    }

    /// Reads a display name such as "vertical bending 3" or "longitudinal disk rocking 1".
    pub fn parse(text: &str) -> Option<Self> {
        let words: Vec<&str> = text.split_whitespace().collect();
        let (plane, rest) = words.split_first()?;
        let plane = match plane.to_ascii_lowercase().as_str() {
            "vertical" => Plane::Vertical,
            "longitudinal" => Plane::Longitudinal,
            "coupled" => Plane::Coupled,
            _ => return None,
        };
        let (order, family) = rest.split_last()?;
        let family = match family.join(" ").to_ascii_lowercase().as_str() {
            "bending" => Family::Bending,
            "disk rocking" => Family::DiskRocking,
            _ => return None,
        };
        let order: u32 = order.parse().ok().filter(|n| *n >= 1)?;
        Some(Self { plane, family, order })
    }
}

impl std::fmt::Display for ModeKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let family = match self.family {
            Family::Bending => "bending",
            Family::DiskRocking => "disk rocking",
        };
        write!(f, "{} {family} {}", self.plane.word(), self.order)
    }
}
