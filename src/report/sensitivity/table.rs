//! The sensitivity study as Markdown: the ranking, every point around each
//! base, and the grid over the top two.

use std::fmt::Write;

use super::vary::shown;
use super::{BASE, Measured, Swing, swings};

/// Everything measured around one base preset.
#[derive(Clone, Debug)]
pub struct Around {
    /// The base preset's name.
    pub name: String,
    /// The base itself.
    pub base: Measured,
    /// One row per (parameter, value), in `--vary` order.
    pub rows: Vec<Measured>,
}

impl Around {
    /// Its parameters' swings, largest first.
    pub fn swings(&self) -> Vec<Swing> {
        swings(self.base.ratio(), &self.rows)
    }
}

/// The grid over two parameters around one base.
#[derive(Clone, Debug)]
pub struct Grid {
    /// The base preset's name.
    pub base: String,
    /// The two parameters' names (rows, then columns).
    pub names: (String, String),
    /// Row-major: every row value with every column value.
    pub points: Vec<Measured>,
}

/// What every table below measured, and how.
fn intro(arounds: &[Around], (reps, goals): (u32, u32)) -> String {
    let names: Vec<String> = arounds.iter().map(|a| format!("`{}`", a.name)).collect();
    format!(
        "# What moves the steady ratio\n\nEach parameter varied one at a time around {}, {reps} repetitions x {goals} goals per point on the base's seeds. \
         A point's ratio is ALVIS's steady state (goals {}-{goals}) over the random baseline's mean time per goal, the baseline re-run at the same point on the same seeds \
         (`q` and the segment lengths change the random walk too). `xF` is F times the base's value (every segment, for the lengths); \
         \"highest / lowest\" ranks the parameters. Made by `alvis-tui sensitivity` (docs/results-sensitivity.md).\n\n",
        names.join(" and "),
        goals / 5 + 1
    )
}

/// The whole study, on a plan of `(reps, goals)`.
pub fn markdown(arounds: &[Around], grid: Option<&Grid>, plan: (u32, u32)) -> String {
    let mut s = intro(arounds, plan);
    s.push_str(&ranking(arounds));
    for around in arounds {
        s.push('\n');
        s.push_str(&points(around));
    }
    if let Some(grid) = grid {
        s.push('\n');
        s.push_str(&grid_table(grid));
    }
    s
}

/// `a.b.name` without its section (`k_r`).
fn short(name: &str) -> &str {
    name.rsplit('.').next().unwrap_or(name)
}

/// One table: each parameter's lowest and highest ratio around each base,
/// in the order of the first base's ranking.
fn ranking(arounds: &[Around]) -> String {
    let all: Vec<Vec<Swing>> = arounds.iter().map(Around::swings).collect();
    let mut header = vec!["parameter".to_string()];
    for a in arounds {
        header.push(format!("`{}` ratio {:.3}: lowest", a.name, a.base.ratio()));
        header.extend(["highest".into(), "highest / lowest".into()]);
    }
    let mut s = format!("| {} |\n|{}\n", header.join(" | "), "---|".repeat(header.len()));
    for first in all.first().into_iter().flatten() {
        let mut cells = vec![format!("`{}`", first.name)];
        for swing in all.iter().filter_map(|sw| sw.iter().find(|x| x.name == first.name)) {
            cells.push(format!("{:.3} ({})", swing.low.1, swing.low.0));
            cells.push(format!("{:.3} ({})", swing.high.1, swing.high.0));
            cells.push(format!("{:.2}", swing.factor()));
        }
        let _ = writeln!(s, "| {} |", cells.join(" | "));
    }
    s
}

/// The row of one point: its levels, then what it measured.
fn cells(m: &Measured) -> Vec<String> {
    vec![
        format!("{:.1}", m.steady.mean),
        format!("{:.1}", m.steady.ci95),
        format!("{:.1}", m.random),
        format!("{:.3}", m.ratio()),
        m.capped.to_string(),
    ]
}

/// Every point around one base, the base first.
fn points(around: &Around) -> String {
    let mut s = format!(
        "One at a time around `{}`:\n\n| parameter | value | set to | steady | ± 95% | random at the point | steady / random | capped |\n|---|---|---|---|---|---|---|---|\n",
        around.name
    );
    let base = [String::from("(base)"), BASE.into(), String::from("-")];
    let _ = writeln!(s, "| {} |", [&base[..], &cells(&around.base)].concat().join(" | "));
    for m in &around.rows {
        let Some((name, level)) = m.point.levels.first() else {
            continue;
        };
        let lead = [format!("`{}`", short(name)), level.label.clone(), shown(&level.value)];
        let _ = writeln!(s, "| {} |", [&lead[..], &cells(m)].concat().join(" | "));
    }
    s
}

/// The grid as a matrix of ratios: a row per value of the first parameter.
fn grid_table(grid: &Grid) -> String {
    let columns: Vec<&Measured> = grid
        .points
        .iter()
        .take_while(|m| m.point.levels[0].1 == grid.points[0].point.levels[0].1)
        .collect();
    let mut s = format!(
        "Grid over `{}` (rows) and `{}` (columns) around `{}`, steady / random (capped goals in brackets where any):\n\n| {} \\ {} |",
        grid.names.0,
        grid.names.1,
        grid.base,
        short(&grid.names.0),
        short(&grid.names.1)
    );
    for c in &columns {
        let level = &c.point.levels[1].1;
        let _ = write!(s, " {} ({}) |", level.label, shown(&level.value));
    }
    let _ = writeln!(s, "\n|{}", "---|".repeat(columns.len() + 1));
    for row in grid.points.chunks(columns.len().max(1)) {
        let level = &row[0].point.levels[0].1;
        let _ = write!(s, "| {} ({}) |", level.label, shown(&level.value));
        for m in row {
            let capped = if m.capped > 0 {
                format!(" [{}]", m.capped)
            } else {
                String::new()
            };
            let _ = write!(s, " {:.3}{capped} |", m.ratio());
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::super::{Point, vary::Level};
    use super::*;
    use crate::sim::lab::experiment::Estimate;
    use crate::sim::model::preset::Preset;

    fn m(levels: &[(&str, &str)], steady: f64, capped: u64) -> Measured {
        Measured {
            point: Point {
                levels: levels
                    .iter()
                    .map(|(n, l)| {
                        (
                            n.to_string(),
                            Level {
                                label: l.to_string(),
                                value: l.to_string(),
                            },
                        )
                    })
                    .collect(),
                preset: Preset::builtin("paper").unwrap(),
            },
            steady: Estimate {
                mean: steady,
                ci95: 5.0,
            },
            random: 500.0,
            capped,
        }
    }

    #[test]
    fn the_tables_name_every_point_and_rank_by_swing() {
        let around = Around {
            name: "paper".into(),
            base: m(&[], 300.0, 0),
            rows: vec![m(&[("alvis.k_r", "x2")], 100.0, 0), m(&[("alvis.m", "1")], 290.0, 3)],
        };
        let text = markdown(&[around], None, (2, 40));
        assert!(text.starts_with("# What moves the steady ratio\n\nEach parameter varied one at a time around `paper`, 2 repetitions x 40 goals"), "{text}");
        assert!(text.contains("steady state (goals 9-40)"), "{text}");
        // k_r swings 0.2..0.6 (3x) and comes first; m 0.58..0.6.
        let k_r = text.find("| `alvis.k_r` | 0.200 (x2) | 0.600 (x1) | 3.00 |").unwrap();
        assert!(k_r < text.find("| `alvis.m` |").unwrap(), "{text}");
        assert!(
            text.contains("| (base) | x1 | - | 300.0 | 5.0 | 500.0 | 0.600 | 0 |"),
            "{text}"
        );
        assert!(
            text.contains("| `m` | 1 | 1 | 290.0 | 5.0 | 500.0 | 0.580 | 3 |"),
            "{text}"
        );
    }

    #[test]
    fn the_grid_is_a_matrix_with_capped_goals_marked() {
        let grid = Grid {
            base: "paper".into(),
            names: ("alvis.k_r".into(), "alvis.eta".into()),
            points: vec![
                m(&[("alvis.k_r", "x1"), ("alvis.eta", "x1")], 300.0, 0),
                m(&[("alvis.k_r", "x1"), ("alvis.eta", "x2")], 250.0, 0),
                m(&[("alvis.k_r", "x2"), ("alvis.eta", "x1")], 100.0, 2),
                m(&[("alvis.k_r", "x2"), ("alvis.eta", "x2")], 50.0, 0),
            ],
        };
        let text = grid_table(&grid);
        assert!(text.contains("| k_r \\ eta | x1 (x1) | x2 (x2) |"), "{text}");
        assert!(text.contains("| x1 (x1) | 0.600 | 0.500 |"), "{text}");
        assert!(text.contains("| x2 (x2) | 0.200 [2] | 0.100 |"), "{text}");
    }
}
