// The timeline: a uPlot chart a robot (a row of charts a scenario) with its orientation error
// (magenta while flipped), the compass peak's error and its side confidence, over shading for
// not PLAYING, its penalties and falls and the backdrop changes, and lines for goals,
// placements and ambiguity events. A cursor shows the slider's time; a click seeks to it.
'use strict';

const shading = { notPlaying: '#e6e6e6', penalty: '#ffd9a8', fall: '#ffbebe', backdrop: '#c8e1fa' };
const eventLines = { goal: '#0a0', placement: '#963cc8', ambiguity: '#b8860b' };
const knownEvents = new Set(['phase', 'goal', 'ballOut', 'penalty', 'fall', 'placement']);

/** Whether an event marks an ambiguity (kinds the referee may add besides the known ones). */
function isAmbiguity(event) {
  return event.type.toLowerCase().includes('ambigu') || !knownEvents.has(event.type);
}

/** [from, to] spans (s) in which the game is not in PLAYING, from the phase events. */
function notPlayingSpans(match) {
  const spans = [];
  let since = 0, playing = false;
  for (const e of match.events) {
    if (e.type !== 'phase') continue;
    const now = e.what === 'playing';
    if (now && !playing) spans.push([since, e.time]);
    if (!now && playing) since = e.time;
    playing = now;
  }
  if (!playing) spans.push([since, match.duration]);
  return spans;
}

class Timeline {
  /** Charts into `container` for `panes` ([{scenario, match}]); onSeek(t) when a chart is clicked. */
  constructor(container, panes, onSeek) {
    this.container = container;
    this.onSeek = onSeek;
    this.time = 0;
    this.charts = [];
    container.textContent = '';
    for (const pane of panes) {
      if (!pane.match) continue;
      pane.match.robots.forEach((robot, index) => this.add(pane, robot, index));
    }
  }

  width() { return Math.max(300, this.container.clientWidth); }

  add(pane, robot, index) {
    const match = pane.match, colour = robotColour(robot);
    const correct = [], flipped = [], compass = [], side = [];
    robot.orientationError.forEach((e, k) => {
      const f = robot.flags[k] & ViewerFlags.flipped;
      correct.push(e === null || f ? null : degrees(e));
      flipped.push(e === null || !f ? null : degrees(e));
      compass.push(robot.compassError[k] === null ? null : degrees(robot.compassError[k]));
      side.push(robot.side[k]);
    });
    const dots = (stroke, size) => ({ stroke, paths: () => null, points: { show: true, size, fill: stroke, width: 0 } });
    const element = document.createElement('div');
    element.className = 'chart';
    this.container.appendChild(element);
    const options = {
      title: `${pane.scenario} \u00b7 team ${robot.team} #${robot.number}`,
      width: this.width(),
      height: 170,
      scales: { x: { time: false, range: [0, match.duration] }, deg: { range: [-180, 180] }, side: { range: [0, 1] } },
      axes: [
        { label: 's', size: 34 },
        { scale: 'deg', label: 'error (deg)', splits: () => [-180, -90, 0, 90, 180], size: 44 },
        { scale: 'side', label: 'side', side: 1, grid: { show: false }, splits: () => [0, 0.5, 1], size: 40 },
      ],
      series: [
        { label: 't (s)', value: (u, v) => (v === null ? '' : v.toFixed(1)) },
        Object.assign({ label: 'orientation error', scale: 'deg' }, dots(colour, 3)),
        Object.assign({ label: 'flipped', scale: 'deg' }, dots(flippedColour, 3)),
        Object.assign({ label: 'compass peak error', scale: 'deg' }, dots('#bbb', 2)),
        { label: 'side confidence', scale: 'side', stroke: colour, width: 1 },
      ],
      cursor: { sync: { key: 'tessera-timeline' }, drag: { x: true, y: false } },
      hooks: {
        drawClear: [(u) => this.drawShading(u, match, index)],
        draw: [(u) => this.drawMarks(u, match, index)],
      },
    };
    const chart = new uPlot(options, [match.time, correct, flipped, compass, side], element);
    // A click (not a drag to zoom) seeks.
    let down = null;
    chart.over.addEventListener('mousedown', (e) => { down = e.clientX; });
    chart.over.addEventListener('mouseup', (e) => {
      if (down !== null && Math.abs(e.clientX - down) < 3) this.onSeek(chart.posToVal(e.offsetX, 'x'));
      down = null;
    });
    this.charts.push(chart);
  }

  span(u, from, to, colour) {
    const x0 = u.valToPos(from, 'x', true), x1 = u.valToPos(to, 'x', true);
    const { left, top, width, height } = u.bbox;
    const a = Math.max(left, Math.min(x0, x1)), b = Math.min(left + width, Math.max(x0, x1));
    if (b <= a) return;
    u.ctx.fillStyle = colour;
    u.ctx.fillRect(a, top, Math.max(1, b - a), height);
  }

  line(u, t, colour, dash) {
    const x = u.valToPos(t, 'x', true), { top, height } = u.bbox;
    u.ctx.save();
    u.ctx.strokeStyle = colour;
    u.ctx.lineWidth = 1.5 * devicePixelRatio;
    if (dash) u.ctx.setLineDash(dash);
    u.ctx.beginPath();
    u.ctx.moveTo(x, top);
    u.ctx.lineTo(x, top + height);
    u.ctx.stroke();
    u.ctx.restore();
  }

  drawShading(u, match, index) {
    for (const [a, b] of notPlayingSpans(match)) this.span(u, a, b, shading.notPlaying);
    for (const c of match.backdropChanges) this.span(u, c.from, Math.min(c.to, match.duration), shading.backdrop);
    for (const e of match.events)
      if (e.robot === index && (e.type === 'penalty' || e.type === 'fall'))
        this.span(u, e.time, e.end < 0 ? match.duration : e.end, shading[e.type]);
  }

  drawMarks(u, match, index) {
    for (const e of match.events) {
      if (e.type === 'goal') this.line(u, e.time, eventLines.goal);
      else if (e.type === 'placement' && e.robot === index) this.line(u, e.time, eventLines.placement);
      else if (isAmbiguity(e) && (e.robot === index || e.robot < 0)) this.line(u, e.time, eventLines.ambiguity, [4, 3]);
    }
    this.line(u, this.time, '#000');
  }

  /** The cursor to t (s). */
  setTime(t) {
    this.time = t;
    for (const chart of this.charts) chart.redraw(false, false);
  }

  resize() {
    for (const chart of this.charts) chart.setSize({ width: this.width(), height: 170 });
  }

  destroy() {
    for (const chart of this.charts) chart.destroy();
    this.charts = [];
  }
}
