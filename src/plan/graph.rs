//! The layered graph of a planning problem, built with petgraph: the reference the exact planner's
//! dynamic programme is checked against, and the peer it is benchmarked against.
//!
//! One layer per path point, one node per available candidate at that point, an edge from every
//! node of a layer to every node of the next with the transition's lexicographic [`Cost`]
//! ([`Cost::charged_edge`]), a virtual source before the first layer and a virtual sink after the
//! last. An uncovered point (an empty layer) breaks the path: the covered stretches on either side
//! are independent, so the graph joins them through a **gap** node (every node of the layer before
//! the gap -> gap -> every node of the layer after it). The edges into a stretch's first layer and
//! out of its last carry the costs a stretch starts and ends with: 0 under the count criteria, the
//! resume and stop charges ([`crate::plan::StopCharges`]) under the time criterion. A path with no
//! covered point at all is a single zero-cost source -> sink edge. The shortest source -> sink
//! distance is therefore the sum of the stretch optima.
//!
//! Size: `sum_i |C_i|` candidate nodes plus one per interior gap plus 2, and
//! `sum_i |C_i| |C_{i+1}|` edges (64 per point at 8 candidates): about 32 bytes per edge, so this
//! graph is `O(n c^2)` in memory, unlike the planner's `O(n c)` programme.

use petgraph::algo::dijkstra;
use petgraph::graph::{DiGraph, NodeIndex};

use super::cost::Cost;
use super::settings::{Criterion, PlanSettings};
use super::time::{check_time, StopCharges};
use crate::candidates::{Availability, Candidate, Run};
use crate::error::{Error, Result};

/// What a node of the layered graph stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Node {
    /// The virtual source, before the first point.
    Source,
    /// The virtual sink, after the last point.
    Sink,
    /// A zero-cost junction standing for an uncovered run between two covered stretches.
    Gap(Run),
    /// Candidate `index` (position in [`Availability::points`]) at 0-based point `point`.
    Candidate {
        /// 0-based point.
        point: usize,
        /// Candidate index at that point.
        index: usize,
    },
}

/// The petgraph layered graph of an availability under some settings.
///
/// # Example
/// ```
/// use ikpath::candidates::{Availability, Candidate, CandidateSet};
/// use ikpath::kinematics::Branch;
/// use ikpath::plan::{LayeredGraph, PlanSettings};
/// let c = |k: usize| Candidate::labelled(Branch::PAPER[k]);
/// let a = Availability::new(CandidateSet::Paper4, vec![vec![c(0), c(1)], vec![c(1)], vec![c(0), c(1)]]).unwrap();
/// let g = LayeredGraph::build(&a, &PlanSettings::default()).unwrap();
/// assert_eq!(g.graph().node_count(), 5 + 2);
/// assert_eq!(g.graph().edge_count(), 2 + 2 + 2 + 2);
/// assert_eq!(g.shortest_cost().primary, 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct LayeredGraph {
    graph: DiGraph<Node, Cost, u32>,
    source: NodeIndex<u32>,
    sink: NodeIndex<u32>,
    offsets: Vec<usize>,
}

impl LayeredGraph {
    /// Builds the graph (see the module docs).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] for invalid settings, or a graph with more than `u32::MAX` nodes or
    /// edges (petgraph's default index type).
    ///
    /// # Complexity
    /// `O(sum_i |C_i| |C_{i+1}|)` time and memory (all edges are stored with their cost).
    pub fn build(availability: &Availability, settings: &PlanSettings) -> Result<LayeredGraph> {
        settings.validate()?;
        let charges = match (settings.criterion, &settings.time) {
            (Criterion::Time, Some(time)) => {
                check_time(availability, time)?;
                StopCharges::of(&settings.joint_step(), time, availability)
            }
            _ => StopCharges::default(), // no charges: every one is 0
        };
        let node_cost = |primary: f64| Cost {
            primary,
            secondary: 0.0,
        };
        let pts = availability.points();
        let nodes: usize = pts.iter().map(Vec::len).sum::<usize>() + pts.len() + 2;
        let edges: usize = pts.iter().map(Vec::len).sum::<usize>() * 2
            + pts.windows(2).map(|w| w[0].len() * w[1].len()).sum::<usize>()
            + 1;
        let limit = u32::MAX as usize;
        if nodes >= limit || edges >= limit {
            return Err(Error::invalid_setting(
                "availability",
                format!("{nodes} nodes, {edges} edges"),
                "too large for the petgraph reference graph (u32 indices)",
            ));
        }
        let mut graph = DiGraph::with_capacity(nodes, edges);
        let source = graph.add_node(Node::Source);
        let mut offsets = Vec::with_capacity(pts.len() + 1);
        // The junction the next covered stretch starts from (source, or a gap node).
        let mut junction = source;
        // Node range of the previous layer, when it is covered.
        let mut prev: Option<(u32, usize)> = None;
        for (i, layer) in pts.iter().enumerate() {
            let first = graph.node_count() as u32;
            offsets.push(first as usize);
            if layer.is_empty() {
                // The first empty layer after a stretch: the gap node the next stretch starts from.
                if let Some((p0, plen)) = prev.take() {
                    let ends: Vec<Cost> = (0..plen).map(|j| node_cost(charges.stop(i - 1, j))).collect();
                    junction = add_gap(&mut graph, p0, &ends, i, pts);
                }
                continue;
            }
            for k in 0..layer.len() {
                graph.add_node(Node::Candidate { point: i, index: k });
            }
            match prev {
                Some((p0, _)) => {
                    let before = &pts[i - 1];
                    for (k, b) in layer.iter().enumerate() {
                        for (j, a) in before.iter().enumerate() {
                            graph.add_edge(
                                NodeIndex::new(p0 as usize + j),
                                NodeIndex::new(first as usize + k),
                                Cost::charged_edge(settings, i - 1, a, b, charges.stop(i - 1, j), charges.resume(i, k)),
                            );
                        }
                    }
                }
                None => {
                    for k in 0..layer.len() {
                        graph.add_edge(
                            junction,
                            NodeIndex::new(first as usize + k),
                            node_cost(charges.resume(i, k)),
                        );
                    }
                }
            }
            prev = Some((first, layer.len()));
        }
        offsets.push(graph.node_count());
        let sink = graph.add_node(Node::Sink);
        match prev {
            Some((p0, plen)) => {
                let last = pts.len() - 1;
                for j in 0..plen {
                    graph.add_edge(NodeIndex::new(p0 as usize + j), sink, node_cost(charges.stop(last, j)));
                }
            }
            // The path ends uncovered: the last junction (source or a gap) leads to the sink.
            None => {
                graph.add_edge(junction, sink, Cost::ZERO);
            }
        }
        Ok(LayeredGraph {
            graph,
            source,
            sink,
            offsets,
        })
    }

    /// The petgraph graph: node weights say what a node stands for, edge weights are costs.
    pub fn graph(&self) -> &DiGraph<Node, Cost, u32> {
        &self.graph
    }

    /// The virtual source.
    pub fn source(&self) -> NodeIndex<u32> {
        self.source
    }

    /// The virtual sink.
    pub fn sink(&self) -> NodeIndex<u32> {
        self.sink
    }

    /// The node of candidate `index` at 0-based point `point`, or `None` when there is no such
    /// candidate.
    pub fn node(&self, point: usize, index: usize) -> Option<NodeIndex<u32>> {
        let first = *self.offsets.get(point)?;
        match self.graph.node_weight(NodeIndex::new(first + index)) {
            Some(Node::Candidate { point: p, index: k }) if *p == point && *k == index => {
                Some(NodeIndex::new(first + index))
            }
            _ => None,
        }
    }

    /// The shortest source -> sink cost by petgraph's Dijkstra (with [`Cost`] as the measure).
    ///
    /// # Complexity
    /// `O((V + E) log V)`.
    pub fn shortest_cost(&self) -> Cost {
        let scores = dijkstra(&self.graph, self.source, Some(self.sink), |e| *e.weight());
        // The sink is always reachable: every layer joins the next, gaps are bridged.
        scores.get(&self.sink).copied().unwrap_or_default()
    }
}

/// When a covered stretch ends at an uncovered point `gap_first`, adds the gap node for the
/// uncovered run starting there, joined from every node of the stretch's last layer (`ends.len()`
/// nodes from `p0`, node `j` at cost `ends[j]`); returns it (the junction the next stretch starts
/// from).
fn add_gap(
    graph: &mut DiGraph<Node, Cost, u32>,
    p0: u32,
    ends: &[Cost],
    gap_first: usize,
    pts: &[Vec<Candidate>],
) -> NodeIndex<u32> {
    let gap_last = (gap_first..pts.len())
        .take_while(|&i| pts[i].is_empty())
        .last()
        .unwrap_or(gap_first);
    let gap = graph.add_node(Node::Gap(Run {
        first: gap_first + 1,
        last: gap_last + 1,
    }));
    for (j, e) in ends.iter().enumerate() {
        graph.add_edge(NodeIndex::new(p0 as usize + j), gap, *e);
    }
    gap
}
