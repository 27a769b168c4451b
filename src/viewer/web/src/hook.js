// The test hook: `?t=SECONDS` (and `&strategy=NAME`) in the page's URL poses the arm at that time;
// the page then writes its state into <pre id="ikpath-state"> as JSON (as text: the DOM escapes
// it), read from its own scene graph.

/**
 * The query: { t: number | null, strategy, overlay, ghosts: string | null, error: string | null }
 * (extras of this page: `overlay`, the strategy drawn as a translucent arm, or `none`; `ghosts`,
 * which reconfiguration ghosts are drawn: `near`, `all` or `off`).
 */
export function readQuery(search) {
  const params = new URLSearchParams(search);
  const out = {
    t: null,
    strategy: params.get('strategy'),
    overlay: params.get('overlay'),
    ghosts: params.get('ghosts'),
    error: null,
  };
  if (out.ghosts !== null && !['near', 'all', 'off'].includes(out.ghosts)) {
    out.error = `ghosts=${out.ghosts} is not near, all or off`;
  }
  const t = params.get('t');
  if (t !== null) {
    const v = Number(t);
    if (t.trim() === '' || !Number.isFinite(v)) out.error = `t=${t} is not a number of seconds`;
    else out.t = v;
  }
  return out;
}

/**
 * The state document of the arm as posed: every link's world matrix (column-major, robot base
 * frame), the tool position, the time, the strategy, and, so that a test can find a link on a
 * screenshot, the camera's view-projection matrix, the canvas rectangle and the window's inner
 * size in CSS pixels.
 */
export function stateOf(view) {
  const links = {};
  view.robot.links.forEach((link, i) => {
    links[link.name] = Array.from(view.arm.links[i].matrixWorld.elements);
  });
  const s = view.strategy;
  const segment = view.segment;
  return {
    ready: true,
    time: view.time,
    duration: s ? s.duration : 0,
    strategy: s ? s.name : null,
    tool_position: view.arm.toolPosition(),
    links,
    joints: view.joints,
    segment: segment ? segment.name : null,
    clearance: view.clearance,
    overlay: view.overlay ? view.overlay.name : null,
    ghosts: view.ghosts,
    webgl: view.webgl,
    camera: view.camera,
  };
}

/** Writes a state (or an error: { ready: false, error }) as the text of <pre id="ikpath-state">. */
export function writeState(doc, state) {
  const pre = doc.getElementById('ikpath-state');
  if (pre) pre.textContent = JSON.stringify(state);
}
