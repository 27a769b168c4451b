// The embedded data document (ikpath::viewer::ViewerData as JSON) and the queries the page makes of
// it: the joint vector and clearance at a time (linear interpolation between the embedded samples),
// the segment at a time. Nothing here is drawn.

/** Reads the JSON the writer embedded in <script type="application/json" id="ikpath-data">. */
export function readData(doc) {
  const el = doc.getElementById('ikpath-data');
  if (!el) throw new Error('no ikpath-data element in the page');
  return JSON.parse(el.textContent);
}

/** The index i of the last sample with times[i] <= t (0 when t is before the first). */
export function sampleIndex(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * The joint vector of a strategy at time t (seconds): the sample itself at a sample time, else the
 * linear interpolation of the two samples around t; t outside [0, duration] is clamped.
 */
export function jointsAt(strategy, t) {
  const { times, joints } = strategy;
  if (times.length === 0) return [0, 0, 0, 0, 0, 0];
  const i = sampleIndex(times, t);
  if (i >= times.length - 1 || t <= times[i]) return joints[i].slice();
  const w = (t - times[i]) / (times[i + 1] - times[i]);
  const a = joints[i];
  const b = joints[i + 1];
  return a.map((v, k) => v + (b[k] - v) * w);
}

/** The clearance (metres) at time t, interpolated like the joints; null when the data has none. */
export function clearanceAt(strategy, t) {
  const c = strategy.clearance;
  if (!c || c.length === 0) return null;
  const { times } = strategy;
  const i = sampleIndex(times, t);
  if (i >= times.length - 1 || t <= times[i]) return c[i];
  const w = (t - times[i]) / (times[i + 1] - times[i]);
  return c[i] + (c[i + 1] - c[i]) * w;
}

/** The segment span holding time t (a boundary belongs to the later span), or null. */
export function segmentAt(strategy, t) {
  const s = strategy.segments;
  for (let i = s.length - 1; i >= 0; i--) {
    if (t >= s[i].start) return s[i];
  }
  return s.length ? s[0] : null;
}

/** The colour of each segment kind, on the timeline and on the executed tool path. */
export const KIND_COLOURS = {
  track: '#3fb950',
  reconf: '#f85149',
  transit: '#d29922',
  approach_retreat: '#58a6ff',
  home: '#bc8cff',
  other: '#8b949e',
};

/** Human words for each kind (the legend). */
export const KIND_WORDS = {
  track: 'tracking',
  reconf: 'reconfiguration',
  transit: 'transit',
  approach_retreat: 'approach / retreat',
  home: 'home',
  other: 'other',
};
