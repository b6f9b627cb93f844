//! The catalogue of a form's fields: what the page shows beside each input (label,
//! hint, unit), the default it starts with and the range it accepts, all from the
//! job that reads the form, so the page holds none of them.

use serde::Serialize;

use wheel_polygon_core::limits::Limit;

/// One choice of a select field.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Choice {
    pub value: &'static str,
    pub label: &'static str,
}

/// One field of a form, keyed as the form (and the errors) name it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Field {
    /// The form key: the input's id on the page and the `field` of its errors.
    pub key: &'static str,
    pub label: &'static str,
    /// Words after the label ("comma separated", "blank: round"); empty for none.
    pub hint: &'static str,
    /// The unit people type, as shown beside the input; empty for none.
    pub unit: &'static str,
    /// The text the field starts with.
    pub default: String,
    /// Allowed range of each number typed, in `unit`; None for a choice.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The range in words ("between 0 and 10 mm"), for a tooltip; empty for a choice.
    pub range: String,
    /// Whether a blank field is allowed (it then means what `hint` says).
    pub optional: bool,
    /// Whether the numbers must be whole.
    pub integer: bool,
    /// Whether the field takes a list (several values separated by commas or ';'):
    /// the page then offers the full keyboard, not the number pad.
    pub list: bool,
    /// The choices of a select field; empty for a typed one.
    pub choices: Vec<Choice>,
}

impl Field {
    /// A typed number in `limit`'s unit and range.
    pub fn number(key: &'static str, label: &'static str, limit: &Limit, default: String) -> Self {
        Self {
            key,
            label,
            hint: "",
            unit: limit.unit,
            default,
            min: Some(limit.min),
            max: Some(limit.max),
            range: limit.range_text(),
            optional: false,
            integer: false,
            list: false,
            choices: Vec::new(),
        }
    }

    /// A select field: its choices as (value, label) pairs.
    pub fn choice(key: &'static str, label: &'static str, default: &str, choices: &[(&'static str, &'static str)]) -> Self {
        Self {
            key,
            label,
            hint: "",
            unit: "",
            default: default.to_string(),
            min: None,
            max: None,
            range: String::new(),
            optional: false,
            integer: false,
            list: false,
            choices: choices.iter().map(|&(value, label)| Choice { value, label }).collect(),
        }
    }

    pub fn hint(mut self, hint: &'static str) -> Self {
        self.hint = hint;
        self
    }

    /// Blank allowed; `hint` says what blank means.
    pub fn optional(mut self, hint: &'static str) -> Self {
        self.optional = true;
        self.hint = hint;
        self
    }

    /// A list of values (commas, or ';' with decimal commas).
    pub fn list(mut self) -> Self {
        self.list = true;
        self
    }

    pub fn integer(mut self) -> Self {
        self.integer = true;
        self
    }

    /// The unit shown when it differs from the limit's (a limit without unit words).
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }
}

/// A number as a form shows it: shortest round-trip text, no trailing ".0".
pub fn text(x: f64) -> String {
    let s = format!("{x}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}
