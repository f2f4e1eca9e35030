//! `odyssey bench explore`: autonomous exploration from an empty inventory, N iterations per
//! run: after each iteration, the distinct items the bot has held, the distinct items it has
//! crafted, the recipes and advancements the server says it has unlocked and the distance it
//! has travelled; as JSON, a Markdown table and an SVG plot of the curves.

use std::future::Future;
use std::path::Path;
use std::time::Duration;

use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::{Provenance, Setup};
use crate::play::prompts::Mode;

/// Totals after one iteration, counted from the run's start.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    pub iteration: usize,
    /// Distinct items the inventory has held.
    pub distinct_items: usize,
    /// Distinct items the skills crafted ("I crafted N X" in their chat).
    pub crafted_items: usize,
    /// Blocks travelled.
    pub distance: f64,
    /// Recipes in the player's recipe book, as the server reports them.
    #[serde(default)]
    pub recipes_unlocked: usize,
    /// Advancements the player has made, as the server reports them.
    #[serde(default)]
    pub advancements: usize,
    pub seconds: f64,
}

/// What exploration cannot show here.
const NOT_EMULATED: [&str; 3] = [
    "recipes unlock when the player holds an ingredient, one per result item; furnace recipes never",
    "only the story advancements made by holding an item (Stone Age, Acquire Hardware, Diamonds!, ...)",
    "no natural spawning of mobs: exploring is never dangerous",
];

#[derive(Clone, Debug)]
pub struct Options {
    pub runs: usize,
    pub first_seed: i64,
    pub iterations: usize,
    /// Game time one task may take.
    pub task_limit: Duration,
    pub setup: Setup,
}

impl Options {
    pub fn seeds(&self) -> Vec<i64> {
        super::seeds(self.runs, self.first_seed)
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Run {
    pub seed: i64,
    pub progress: Vec<Progress>,
    pub completed: Vec<String>,
    pub failed: Vec<String>,
    pub ended: String,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Results {
    #[serde(flatten)]
    pub provenance: Provenance,
    pub iterations: usize,
    pub runs: Vec<Run>,
}

/// The suite's name in its results (`--resume` checks it).
pub const BENCHMARK: &str = "autonomous exploration (Odyssey)";

/// Exploration's one task, as `--resume` names it.
pub(crate) const TASK: &str = "explore";

impl super::SuiteRun for Run {
    fn task(&self) -> &str {
        TASK
    }
    fn seed(&self) -> i64 {
        self.seed
    }
}

impl super::Suite for Options {
    type Task = &'static str;
    type Run = Run;
    type Results = Results;
    fn tasks(&self) -> Vec<&'static str> {
        vec![TASK]
    }
    fn seeds(&self) -> Vec<i64> {
        Options::seeds(self)
    }
    fn task_name(task: &'static str) -> &'static str {
        task
    }
    fn play(&self, _: &'static str, seed: i64) -> impl Future<Output = anyhow::Result<Run>> {
        explore(self, seed)
    }
    fn results(&self, runs: Vec<Run>) -> Results {
        Results {
            provenance: self
                .setup
                .provenance(BENCHMARK, Options::seeds(self), &NOT_EMULATED),
            iterations: self.iterations,
            runs,
        }
    }
}

async fn explore(options: &Options, seed: i64) -> anyhow::Result<Run> {
    let mut run_options = options.setup.run_options(
        None,
        Mode::Explore,
        seed,
        options.iterations,
        options.task_limit,
    );
    // The budget is the iterations; each task has its own time limit.
    run_options.max_ticks = None;
    let (summary, hooks) = options.setup.play(run_options, Vec::new()).await?;
    Ok(Run {
        seed,
        progress: hooks.progress,
        completed: summary.completed,
        failed: summary.failed,
        ended: summary.ended,
    })
}

/// One iteration's means over the runs.
struct Means {
    iteration: usize,
    items: f64,
    crafted: f64,
    recipes: f64,
    advancements: f64,
    distance: f64,
}

/// The mean over runs of each curve at each iteration that every run reached.
fn means(results: &Results) -> Vec<Means> {
    let reached = results
        .runs
        .iter()
        .map(|run| run.progress.len())
        .min()
        .unwrap_or(0);
    (0..reached)
        .map(|i| {
            let n = results.runs.len() as f64;
            let mean = |value: fn(&Progress) -> f64| {
                results
                    .runs
                    .iter()
                    .map(|run| value(&run.progress[i]))
                    .sum::<f64>()
                    / n
            };
            Means {
                iteration: i + 1,
                items: mean(|p| p.distinct_items as f64),
                crafted: mean(|p| p.crafted_items as f64),
                recipes: mean(|p| p.recipes_unlocked as f64),
                advancements: mean(|p| p.advancements as f64),
                distance: mean(|p| p.distance),
            }
        })
        .collect()
}

/// Per iteration (that ran a skill in every run), the means over runs.
pub fn markdown(results: &Results) -> String {
    let mut out = String::from(
        "| Iteration | Distinct items | Items crafted | Recipes unlocked | Advancements | Distance (blocks) |\n|---|---|---|---|---|---|\n",
    );
    for Means {
        iteration,
        items,
        crafted,
        recipes,
        advancements,
        distance,
    } in means(results)
    {
        out.push_str(&format!("| {iteration} | {items:.1} | {crafted:.1} | {recipes:.1} | {advancements:.1} | {distance:.0} |\n"));
    }
    for run in &results.runs {
        out.push_str(&format!(
            "\nseed {}: done {}; failed {}; ended: {}",
            run.seed,
            run.completed.join(", "),
            run.failed.join(", "),
            run.ended
        ));
    }
    out.push('\n');
    out.push_str(&super::footnote(&results.provenance));
    out
}

/// Two panels against iterations, a line per run and measure: distinct items, items crafted
/// and advancements on the left; recipes unlocked, which count in the hundreds, on the right.
pub fn plot(results: &Results, path: &Path) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (1000, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let caption = format!(
        "Exploration: {} ({})",
        results.provenance.model, results.provenance.commit
    );
    let root = root.titled(&caption, ("sans-serif", 20))?;
    let (left, right) = root.split_horizontally(560);
    let items: [Measure; 3] = [
        ("distinct items", |p| p.distinct_items, 2),
        ("items crafted", |p| p.crafted_items, 1),
        ("advancements", |p| p.advancements, 1),
    ];
    panel(&left, results, "items", &items)?;
    panel(
        &right,
        results,
        "recipes unlocked",
        &[("recipes unlocked", |p| p.recipes_unlocked, 2)],
    )?;
    root.present()?;
    Ok(())
}

type Area<'a> = plotters::drawing::DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// A curve to draw: its name, the value it plots, its line width.
type Measure = (&'static str, fn(&Progress) -> usize, u32);

/// One chart of `measures` (name, value, line width), each run in its colour.
fn panel(
    area: &Area,
    results: &Results,
    y_label: &str,
    measures: &[Measure],
) -> anyhow::Result<()> {
    let longest = results
        .runs
        .iter()
        .map(|run| run.progress.len())
        .max()
        .unwrap_or(0)
        .max(1);
    let points = || results.runs.iter().flat_map(|run| run.progress.iter());
    let highest = points()
        .flat_map(|p| measures.iter().map(move |(_, value, _)| value(p)))
        .max()
        .unwrap_or(0)
        .max(1);
    let mut chart = ChartBuilder::on(area)
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0..longest, 0..highest + 1)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc(y_label)
        .draw()?;
    for (index, run) in results.runs.iter().enumerate() {
        let colour = Palette99::pick(index).to_rgba();
        for (rank, (name, value, width)) in measures.iter().enumerate() {
            let style = colour.mix(1.0 - 0.3 * rank as f64).stroke_width(*width);
            let curve: Vec<(usize, usize)> = std::iter::once((0, 0))
                .chain(run.progress.iter().map(|p| (p.iteration, value(p))))
                .collect();
            chart
                .draw_series(LineSeries::new(curve, style))?
                .label(format!("seed {}: {name}", run.seed))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn results() -> Results {
        let progress = |items: &[usize]| {
            items
                .iter()
                .enumerate()
                .map(|(i, &n)| Progress {
                    iteration: i + 1,
                    distinct_items: n,
                    crafted_items: n / 2,
                    distance: 10.0 * (i + 1) as f64,
                    recipes_unlocked: 3 * n,
                    advancements: n / 3,
                    seconds: 0.0,
                })
                .collect()
        };
        let run = |seed, items: &[usize]| Run {
            seed,
            progress: progress(items),
            completed: vec![],
            failed: vec![],
            ended: "budget".into(),
        };
        Results {
            provenance: Provenance {
                benchmark: "b".into(),
                commit: "c".into(),
                server: "s".into(),
                model: "m".into(),
                seeds: vec![1, 2],
                skills: vec![],
                not_emulated: vec![],
            },
            iterations: 3,
            runs: vec![run(1, &[1, 3, 4]), run(2, &[2, 5])],
        }
    }

    #[test]
    fn the_table_averages_the_iterations_every_run_reached() {
        let table = markdown(&results());
        assert!(
            table.contains(
                "| 1 | 1.5 | 0.5 | 4.5 | 0.0 | 10 |\n| 2 | 4.0 | 1.5 | 12.0 | 1.0 | 20 |\n\n"
            ),
            "{table}"
        );
    }

    #[test]
    fn the_plot_is_an_svg_with_a_curve_per_run() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("curves.svg");
        plot(&results(), &path).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("seed 2: distinct items"),
            "{}",
            &svg[..200.min(svg.len())]
        );
        assert!(svg.matches("<polyline").count() >= 8, "{svg}");
        assert!(svg.contains("seed 1: recipes unlocked") && svg.contains("seed 1: advancements"));
    }
}
