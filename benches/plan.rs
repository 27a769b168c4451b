//! The exact planner at scale: 8 candidates per point, n = 10^3 .. 10^6 points.
//!
//! Groups:
//! - `plan/search`: [`Exact::solve`] (the layer-order DP, its backtrack and the shared evaluation);
//! - `plan/graph_build`: building the petgraph [`LayeredGraph`] (64 edges per point);
//! - `plan/dijkstra`: petgraph's Dijkstra on that graph (the peer the DP is compared with).
//!
//! The petgraph groups stop at 10^5 points by default: at 10^6 the graph holds 64 million edges
//! (about 2 GB) and one Dijkstra run takes seconds. Set `IKPATH_BENCH_BIG=1` to include 10^6
//! there too. Every measurement first checks its correctness witness: the DP's optimal cost equals
//! Dijkstra's (bit for bit; one covered stretch) wherever both run.
//!
//! Run with short times on a shared machine:
//! `cargo bench --bench plan -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use ikpath::plan::{graph::LayeredGraph, Exact, Problem};

#[path = "support/plan_instance.rs"]
mod plan_instance;
use plan_instance::{instance, settings};

fn cert(p: &ikpath::Plan) -> &ikpath::plan::Certificate {
    p.certificate.as_ref().expect("an exact plan carries its certificate")
}

fn sizes() -> (Vec<usize>, usize) {
    let big = std::env::var("IKPATH_BENCH_BIG").is_ok_and(|v| v == "1");
    (
        vec![1_000, 10_000, 100_000, 1_000_000],
        if big { 1_000_000 } else { 100_000 },
    )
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
        if n > petgraph_max {
            continue;
        }
        let graph = LayeredGraph::build(&a, &s).expect("graph fits u32 indices");
        let dj = graph.shortest_cost();
        assert_eq!(
            (dj.primary, dj.secondary.to_bits()),
            (cert(&sol).cost.primary, cert(&sol).cost.secondary.to_bits()),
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

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = plan
}
criterion_main!(benches);
