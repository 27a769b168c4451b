//! Peak memory and wall time of the exact planner on a synthetic 8-candidate instance, or on the
//! free-axis instance (288 candidates per point).
//!
//! `cargo run --release --example plan_rss -- [N] [graph] [free]`: plans N points (default 10^6) x 8
//! candidates (with `free`: N x 288, Experiment 4 with the tool axis free) with the reconfiguration
//! criterion and prints the time, the optimal cost (the correctness witness) and the peak resident
//! set (`VmHWM` from /proc/self/status, Linux). With `graph`, also builds the petgraph layered graph
//! and runs petgraph's Dijkstra on it.

use std::time::Instant;

use ikpath::plan::{Exact, LayeredGraph, Problem};

#[path = "../benches/support/plan_instance.rs"]
mod plan_instance;
use plan_instance::{free_axis_instance, instance, settings};

fn vm_hwm() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM")).map(|l| l.trim().to_string()))
        .unwrap_or_else(|| "VmHWM unavailable".into())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1_000_000);
    let graph = args.iter().any(|a| a == "graph");
    let free = args.iter().any(|a| a == "free");
    let t = Instant::now();
    let (a, s) = if free {
        free_axis_instance(n)
    } else {
        (instance(n), settings())
    };
    eprintln!(
        "instance: {n} points x {} in {:.3} s; {}",
        a.points()[0].len(),
        t.elapsed().as_secs_f64(),
        vm_hwm()
    );
    // Best of three runs (the machine is shared; the minimum is the least disturbed).
    let mut best = f64::INFINITY;
    let mut sol = None;
    for _ in 0..3 {
        let t = Instant::now();
        let s = Exact::default().solve(&Problem::new(&a, &s)).expect("valid problem");
        best = best.min(t.elapsed().as_secs_f64());
        sol = Some(s);
    }
    let sol = sol.expect("ran three times");
    let cert = sol.certificate.as_ref().expect("the exact planner certifies its plan");
    println!(
        "exact (best of 3): {:.6} s, cost (primary {}, secondary {:.6}), status {:?}; {}",
        best,
        cert.cost.primary,
        cert.cost.secondary,
        cert.status,
        vm_hwm()
    );
    if graph {
        let t = Instant::now();
        let g = LayeredGraph::build(&a, &s).expect("graph fits u32 indices");
        println!(
            "graph build: {:.3} s, {} nodes, {} edges; {}",
            t.elapsed().as_secs_f64(),
            g.graph().node_count(),
            g.graph().edge_count(),
            vm_hwm()
        );
        let t = Instant::now();
        let c = g.shortest_cost();
        println!(
            "dijkstra: {:.3} s, cost (primary {}, secondary {:.6}), equal to the DP: {}; {}",
            t.elapsed().as_secs_f64(),
            c.primary,
            c.secondary,
            c == cert.cost,
            vm_hwm()
        );
    }
}
