//! The arrays FMI 3.0 can declare over a table's scalars: the variables
//! `p[1]s`, `p[2]s`, ... `p[n]s` (one index, running from 1 without a
//! gap, all of one kind, causality, variability, `initial` and unit)
//! form the array `ps` of n elements, `wheel[1].x` to `wheel[4].x` the
//! array `wheels.x`. FMI 2.0 has no arrays and ignores them; the FMI 3.0
//! layer reads and writes an array as its scalars, in index order, so
//! both names reach the same values.

use std::collections::BTreeMap;

use crate::variables::{Kind, Variable, VariableTable};

/// Value reference of the first array; the arrays follow in the order
/// of their first elements' value references.
pub const ARRAY_VR_BASE: u32 = 1_000_000;

/// An array over scalars of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayVariable {
    /// Its name: the scalars' name without the index, the indexed part
    /// in the plural.
    pub name: String,
    /// Its value reference, from [`ARRAY_VR_BASE`] up.
    pub vr: u32,
    /// The scalars' value references, element 1 first.
    pub elements: Vec<u32>,
    /// Position in the table of element 1, whose kind, causality,
    /// variability, `initial` and unit the array has.
    pub first: usize,
    /// What the array holds: the elements' common description with the
    /// index as `i`, or element 1's where they differ otherwise.
    pub description: String,
}

/// A name with exactly one index: the part before it, the index, the rest.
fn one_index(name: &str) -> Option<(&str, usize, &str)> {
    let open = name.find('[')?;
    let close = open + name[open..].find(']')?;
    let rest = &name[close + 1..];
    if rest.contains('[') || name[..open].is_empty() {
        return None;
    }
    let index = name[open + 1..close].parse().ok()?;
    Some((&name[..open], index, rest))
}

/// `description` of element `index` with its standalone `index` as `i`.
fn generic(description: &str, index: usize) -> String {
    let index = index.to_string();
    let words: Vec<&str> = description.split(' ').collect();
    words
        .iter()
        .map(|w| {
            let digits = w.trim_end_matches(|c: char| !c.is_ascii_alphanumeric());
            if digits == index {
                w.replacen(&index, "i", 1)
            } else {
                (*w).to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The arrays over `variables` (in value-reference order).
pub fn arrays_of<B>(variables: &[Variable<B>]) -> Vec<ArrayVariable> {
    let mut groups: BTreeMap<(String, String), Vec<(usize, usize)>> = BTreeMap::new();
    for (k, v) in variables.iter().enumerate() {
        if let Some((prefix, index, rest)) = one_index(&v.name) {
            groups
                .entry((prefix.to_owned(), rest.to_owned()))
                .or_default()
                .push((index, k));
        }
    }
    let mut arrays: Vec<ArrayVariable> = groups
        .into_iter()
        .filter_map(|((prefix, rest), mut members)| {
            members.sort();
            let (_, first) = members[0];
            let f = &variables[first];
            let alike = |v: &Variable<B>| {
                (v.kind, v.causality, v.variability, v.initial, v.unit)
                    == (f.kind, f.causality, f.variability, f.initial, f.unit)
            };
            let complete = members
                .iter()
                .enumerate()
                .all(|(j, &(index, k))| index == j + 1 && alike(&variables[k]));
            if !complete || members.len() < 2 || f.kind == Kind::String {
                return None;
            }
            let common = generic(&f.description, 1);
            let same = members
                .iter()
                .all(|&(index, k)| generic(&variables[k].description, index) == common);
            Some(ArrayVariable {
                name: format!("{prefix}s{rest}"),
                vr: 0,
                elements: members.iter().map(|&(_, k)| variables[k].vr).collect(),
                first,
                description: if same { common } else { f.description.clone() },
            })
        })
        .collect();
    arrays.sort_by_key(|a| a.elements[0]);
    for (k, a) in arrays.iter_mut().enumerate() {
        a.vr = ARRAY_VR_BASE + k as u32;
    }
    arrays
}

impl<B> VariableTable<B> {
    /// `vrs` with every array's value reference replaced by its
    /// elements': the scalars of `kind` a call reads or writes, in the
    /// order of its values. An array of another kind, or an unknown one,
    /// is refused by name; `type_name` is the caller's name of `kind`.
    pub fn expand_arrays(
        &self,
        vrs: &[u32],
        kind: Kind,
        type_name: &str,
    ) -> Result<Vec<u32>, String> {
        let mut scalars = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            if vr < ARRAY_VR_BASE {
                scalars.push(vr);
                continue;
            }
            let array = self
                .arrays
                .get((vr - ARRAY_VR_BASE) as usize)
                .ok_or_else(|| format!("unknown {type_name} value reference {vr}"))?;
            if self.variables[array.first].kind != kind {
                return Err(format!(
                    "{} (value reference {vr}) is not a {type_name} array",
                    array.name
                ));
            }
            scalars.extend_from_slice(&array.elements);
        }
        Ok(scalars)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Causality, Initial, Variability};

    fn scalar(name: &str, vr: u32, unit: &'static str, description: &str) -> Variable<()> {
        Variable {
            name: name.to_owned(),
            vr,
            kind: Kind::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Initial::Calculated,
            unit,
            description: description.to_owned(),
            start: None,
            binding: (),
        }
    }

    #[test]
    fn indexed_scalars_of_one_kind_form_an_array() {
        let vars = [
            scalar("wheel[1].z", 10, "m", "Rail under wheel 1"),
            scalar("wheel[2].z", 20, "m", "Rail under wheel 2"),
            scalar("wheel[3].z", 30, "m", "Rail under wheel 3"),
            scalar("monitor.z", 5, "m", "Rail at the monitor"),
        ];
        let arrays = arrays_of(&vars);
        assert_eq!(arrays.len(), 1);
        let a = &arrays[0];
        assert_eq!(
            (a.name.as_str(), a.vr, a.first),
            ("wheels.z", ARRAY_VR_BASE, 0)
        );
        assert_eq!(a.elements, [10, 20, 30]);
        assert_eq!(a.description, "Rail under wheel i");
    }

    #[test]
    fn gaps_mixed_units_and_two_indices_form_none() {
        let gap = [scalar("a[1].z", 1, "m", ""), scalar("a[3].z", 3, "m", "")];
        let units = [scalar("b[1].z", 1, "m", ""), scalar("b[2].z", 2, "N", "")];
        let two = [
            scalar("c[1].d[1]", 1, "m", ""),
            scalar("c[2].d[1]", 2, "m", ""),
        ];
        for vars in [&gap[..], &units[..], &two[..]] {
            assert!(arrays_of(vars).is_empty(), "{:?}", vars[0].name);
        }
    }
}
