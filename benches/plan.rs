//! The exact planner at scale.
//!
//! Groups:
//! - `plan/search`: [`Exact::solve`] (the layer-order DP, its backtrack and the shared evaluation),
//!   8 candidates per point, n = 10^3 .. 10^6;
//! - `plan/graph_build`, `plan/dijkstra`: the petgraph [`LayeredGraph`] of the same instances (64
//!   edges per point) and petgraph's Dijkstra on it, the peer the DP is compared with;
//! - `plan/time_search`: [`Exact::solve`] under the time criterion on the same instances (durations
//!   from the timing model: continuous steps and jerk-limited rest-to-rest reconfigurations), each
//!   beside `plan/search` in the same run; at 10^3 and 10^4 points checked against Dijkstra;
//! - `plan/free_axis_search`: the tool axis free (36 angles x 8 branches = 288 candidates per point,
//!   Experiment 4, no joint limits), n = 10^3 and 10^4;
//! - `plan/free_axis_dijkstra`: petgraph's Dijkstra on the 1000-point free-axis graph (83 million
//!   edges, about 2.7 GB).
//!
//! The petgraph groups of the 8-candidate instance stop at 10^5 points by default: at 10^6 the graph
//! holds 64 million edges (about 2 GB) and one Dijkstra run takes seconds. Set `IKPATH_BENCH_BIG=1`
//! to include 10^6 there too. Every measurement first checks its correctness witness: the DP's
//! optimal cost equals Dijkstra's (bit for bit; one covered stretch) wherever both run. Beside
//! criterion's wall-clock figures each free-axis group prints the thread CPU time of one run (the
//! figure to compare on a shared machine).
//!
//! Run with short times on a shared machine:
//! `cargo bench --bench plan -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use ikpath::plan::{Exact, LayeredGraph, Problem};

#[path = "support/plan_instance.rs"]
mod plan_instance;
use plan_instance::{free_axis_instance, instance, settings, time_settings};

#[path = "support/thread_cpu.rs"]
mod thread_cpu;
use thread_cpu::thread_cpu;

fn cert(p: &ikpath::plan::Plan) -> &ikpath::plan::Certificate {
    p.certificate.as_ref().expect("an exact plan carries its certificate")
}

fn sizes() -> (Vec<usize>, usize) {
    let big = std::env::var("IKPATH_BENCH_BIG").is_ok_and(|v| v == "1");
    (
        vec![1_000, 10_000, 100_000, 1_000_000],
        if big { 1_000_000 } else { 100_000 },
    )
}

/// The least thread CPU time of `reps` runs of `f`, seconds.
fn cpu_time(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = thread_cpu();
            f();
            thread_cpu() - t
        })
        .fold(f64::INFINITY, f64::min)
}

fn plan(c: &mut Criterion) {
    let (all, petgraph_max) = sizes();
    let s = settings();
    for &n in &all {
        let a = instance(n);
        let problem = Problem::new(&a, &s);
        let sol = Exact::default().solve(&problem).expect("valid problem");
        eprintln!(
            "n = {n}: DP optimum (primary {}, secondary {:.9}), status {:?}",
            cert(&sol).cost.primary,
            cert(&sol).cost.secondary,
            cert(&sol).status
        );
        let mut g = c.benchmark_group("plan/search");
        g.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            g.sample_size(10);
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &problem, |b, p| {
            b.iter(|| black_box(Exact::default().solve(black_box(p)).expect("valid problem")))
        });
        g.finish();
        time_search(c, &a, &problem);
        if n > petgraph_max {
            continue;
        }
        let graph = LayeredGraph::build(&a, &s).expect("graph fits u32 indices");
        let dj = graph.shortest_cost();
        assert_eq!(
            (dj.primary.to_bits(), dj.secondary.to_bits()),
            (cert(&sol).cost.primary.to_bits(), cert(&sol).cost.secondary.to_bits()),
            "DP and Dijkstra disagree at n = {n}"
        );
        let mut g = c.benchmark_group("plan/graph_build");
        g.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            g.sample_size(10);
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &a, |b, a| {
            b.iter(|| black_box(LayeredGraph::build(black_box(a), &s).expect("graph fits")))
        });
        g.finish();
        let mut g = c.benchmark_group("plan/dijkstra");
        g.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            g.sample_size(10);
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &graph, |b, graph| {
            b.iter(|| black_box(graph.shortest_cost()))
        });
        g.finish();
    }
}

/// The time criterion on the instance of `count` (the count criterion's problem), beside it: both
/// thread CPU times, their ratio, and at up to 10^4 points Dijkstra's optimum on the same graph.
fn time_search(c: &mut Criterion, a: &ikpath::candidates::Availability, count: &Problem<'_>) {
    let n = a.len();
    let s = time_settings(n);
    let problem = Problem::new(a, &s);
    let sol = Exact::default().solve(&problem).expect("valid problem");
    let reps = if n >= 100_000 { 1 } else { 5 };
    let t_time = cpu_time(reps, || {
        black_box(Exact::default().solve(&problem).expect("valid problem"));
    });
    let t_count = cpu_time(reps, || {
        black_box(Exact::default().solve(count).expect("valid problem"));
    });
    eprintln!(
        "n = {n}: time DP optimum {:.6} s (secondary {:.6}), {} reconfigurations; thread CPU time DP {:.3} ms, count DP {:.3} ms ({:.2}x)",
        cert(&sol).cost.primary,
        cert(&sol).cost.secondary,
        sol.metrics.reconfigurations.unwrap_or(0),
        t_time * 1e3,
        t_count * 1e3,
        t_time / t_count
    );
    if n <= 10_000 {
        let dj = LayeredGraph::build(a, &s)
            .expect("graph fits u32 indices")
            .shortest_cost();
        assert_eq!(
            (dj.primary.to_bits(), dj.secondary.to_bits()),
            (cert(&sol).cost.primary.to_bits(), cert(&sol).cost.secondary.to_bits()),
            "time DP and Dijkstra disagree at n = {n}"
        );
    }
    let mut g = c.benchmark_group("plan/time_search");
    g.throughput(Throughput::Elements(n as u64));
    if n >= 100_000 {
        g.sample_size(10);
    }
    g.bench_with_input(BenchmarkId::from_parameter(n), &problem, |b, p| {
        b.iter(|| black_box(Exact::default().solve(black_box(p)).expect("valid problem")))
    });
    g.finish();
}

fn free_axis(c: &mut Criterion) {
    for n in [1_000, 10_000] {
        let (a, s) = free_axis_instance(n);
        let problem = Problem::new(&a, &s);
        let sol = Exact::default().solve(&problem).expect("valid problem");
        let cpu = cpu_time(5, || {
            black_box(Exact::default().solve(&problem).expect("valid problem"));
        });
        eprintln!(
            "free axis, n = {n} x 288: DP optimum (primary {}, secondary {:.9}), status {:?}; thread CPU {:.1} ms",
            cert(&sol).cost.primary,
            cert(&sol).cost.secondary,
            cert(&sol).status,
            cpu * 1e3
        );
        let mut g = c.benchmark_group("plan/free_axis_search");
        g.throughput(Throughput::Elements(n as u64));
        g.sample_size(10);
        g.bench_with_input(BenchmarkId::from_parameter(n), &problem, |b, p| {
            b.iter(|| black_box(Exact::default().solve(black_box(p)).expect("valid problem")))
        });
        g.finish();
        if n != 1_000 {
            continue;
        }
        let graph = LayeredGraph::build(&a, &s).expect("graph fits u32 indices");
        let mut dj = graph.shortest_cost();
        let dj_cpu = cpu_time(1, || dj = graph.shortest_cost());
        assert_eq!(
            (dj.primary.to_bits(), dj.secondary.to_bits()),
            (cert(&sol).cost.primary.to_bits(), cert(&sol).cost.secondary.to_bits()),
            "DP and Dijkstra disagree on the free-axis instance"
        );
        eprintln!(
            "free axis, n = {n}: petgraph graph {} nodes, {} edges; Dijkstra optimum equal to the DP's; thread CPU {:.0} ms ({:.0}x the DP)",
            graph.graph().node_count(),
            graph.graph().edge_count(),
            dj_cpu * 1e3,
            dj_cpu / cpu
        );
        let mut g = c.benchmark_group("plan/free_axis_dijkstra");
        g.throughput(Throughput::Elements(n as u64));
        g.sample_size(10);
        g.bench_with_input(BenchmarkId::from_parameter(n), &graph, |b, graph| {
            b.iter(|| black_box(graph.shortest_cost()))
        });
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = plan, free_axis
}
criterion_main!(benches);
