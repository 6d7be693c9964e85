// The match viewer's page: reads the embedded data (Evaluation/ReportHtml.h), shows the chosen
// match of every scenario side by side on one clock (play/pause, speed, time slider), the
// chosen robot's camera, the timeline, the events and the report's tables.
'use strict';

const $ = (id) => document.getElementById(id);

/** Viewer data (ViewerData.h) in SI units: s, m, rad, shares; camera samples by robot. */
function prepareMatch(raw) {
  const si = (a) => a.map((v) => (v === null ? null : v / 1000));
  const shares = (a) => a.map((v) => v / 100);
  const density = (bins) => { // 360 shares of the peak from [bin, per cent] pairs; [] if there are none
    if (!bins.length) return [];
    const dense = new Array(360).fill(0);
    for (const [bin, percent] of bins) dense[bin] = percent / 100;
    return dense;
  };
  const match = Object.assign({}, raw);
  match.time = si(raw.time);
  match.ball = { x: si(raw.ball.x), y: si(raw.ball.y) };
  match.robots = raw.robots.map((r) => {
    const robot = { team: r.team, number: r.number, flags: r.flags };
    for (const key of ['x', 'y', 'heading', 'estimateX', 'estimateY', 'estimateHeading', 'orientationError',
      'compassError', 'side'])
      robot[key] = si(r[key]);
    return robot;
  });
  match.samplesByRobot = match.robots.map(() => []);
  for (const s of raw.camera) {
    const sample = Object.assign({}, s, {
      time: s.time / 1000, truth: s.truth / 1000, estimate: s.estimate / 1000, peak: s.peak / 1000,
      seen: s.seen.map(shares), learned: s.learned.map(shares), pdf: density(s.pdf),
    });
    if (match.samplesByRobot[s.robot]) match.samplesByRobot[s.robot].push(sample);
  }
  for (const samples of match.samplesByRobot) samples.sort((a, b) => a.time - b.time);
  return match;
}

function tableElement(table) {
  const wrap = document.createElement('div'), element = document.createElement('table');
  wrap.className = 'tables-scroll';
  const title = document.createElement('h3');
  title.textContent = table.title;
  const head = element.createTHead().insertRow();
  for (const cell of table.head) head.appendChild(document.createElement('th')).textContent = cell;
  const body = element.createTBody();
  for (const row of table.rows) {
    const tr = body.insertRow();
    for (const cell of row) tr.insertCell().textContent = cell;
  }
  wrap.append(title, element);
  return wrap;
}

class Viewer {
  constructor(data) {
    this.data = data;
    this.scenarios = data.scenarios.map((s) => ({ name: s.name, missing: s.missing, matches: s.matches.map(prepareMatch) }));
    this.seeds = [...new Set(this.scenarios.flatMap((s) => s.matches.map((m) => m.seed)))].sort((a, b) => a - b);
    this.time = 0;
    this.playing = false;
    this.cameraPane = 0;
    this.robot = 0;
    this.camera = new CameraView(data.binColours);
    this.header();
    this.controls();
    this.choose(this.seeds[0]);
    for (const table of data.tables) $('tables').appendChild(tableElement(table));
    window.addEventListener('resize', () => {
      this.timeline.resize();
      this.draw();
    });
  }

  header() {
    $('title').textContent = this.data.title;
    document.title = this.data.title;
    $('subtitle').textContent = this.data.subtitle;
    const missing = this.scenarios.flatMap((s) => s.missing.map((m) => `${s.name}/${m}`));
    if (missing.length) {
      $('missing').hidden = false;
      $('missing').textContent = `No viewer data (viewer.json) for ${missing.join(', ')}: played before the viewer ` +
        'existed? Play them again to see them here.';
    }
  }

  controls() {
    const select = $('match');
    for (const seed of this.seeds) select.add(new Option(`seed ${seed}`, seed));
    select.addEventListener('change', () => this.choose(Number(select.value)));
    $('play').addEventListener('click', () => this.play(!this.playing));
    $('time').addEventListener('input', () => this.seek(Number($('time').value), true));
    $('robot').addEventListener('change', () => {
      [this.cameraPane, this.robot] = $('robot').value.split(':').map(Number);
      this.draw();
    });
    document.addEventListener('keydown', (e) => {
      if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') return;
      if (e.key === ' ') { e.preventDefault(); this.play(!this.playing); }
      if (e.key === 'ArrowRight') this.seek(this.time + 1);
      if (e.key === 'ArrowLeft') this.seek(this.time - 1);
    });
  }

  /** The matches of `seed`, a pane each scenario. */
  choose(seed) {
    this.panes = this.scenarios.map((s) => ({ scenario: s.name, match: s.matches.find((m) => m.seed === seed) }));
    this.duration = Math.max(1, ...this.panes.map((p) => (p.match ? p.match.duration : 0)));
    $('time').max = this.duration;
    const fields = $('fields');
    fields.textContent = '';
    this.fields = this.panes.map((pane, p) => {
      const figure = document.createElement('figure'), caption = document.createElement('figcaption');
      const canvas = document.createElement('canvas'), status = document.createElement('div');
      caption.textContent = this.panes.length > 1 ? pane.scenario : `${pane.scenario}, seed ${seed}`;
      status.className = 'status';
      canvas.className = 'field';
      figure.append(caption, canvas, status);
      fields.appendChild(figure);
      const view = pane.match ? new FieldView(canvas, pane.match.field) : null;
      canvas.addEventListener('click', (e) => {
        const robot = view ? view.robotNear(e.offsetX, e.offsetY) : -1;
        if (robot >= 0) this.selectRobot(p, robot);
      });
      return { view, status };
    });
    const robots = $('robot');
    robots.textContent = '';
    this.panes.forEach((pane, p) => {
      if (!pane.match) return;
      pane.match.robots.forEach((r, i) => {
        const prefix = this.panes.length > 1 ? `${pane.scenario}: ` : '';
        robots.add(new Option(`${prefix}team ${r.team} #${r.number}`, `${p}:${i}`));
      });
    });
    if (!this.panes[this.cameraPane] || !this.panes[this.cameraPane].match) this.cameraPane = 0;
    if (this.timeline) this.timeline.destroy();
    this.timeline = new Timeline($('charts'), this.panes, (t) => this.seek(t));
    this.events();
    this.selectRobot(this.cameraPane, this.robot);
  }

  selectRobot(pane, robot) {
    const match = this.panes[pane] && this.panes[pane].match;
    this.cameraPane = pane;
    this.robot = match && robot < match.robots.length ? robot : 0;
    $('robot').value = `${this.cameraPane}:${this.robot}`;
    this.events();
    this.draw();
  }

  /** The events of the camera's match, each a link to its time. */
  events() {
    const list = $('event-list'), pane = this.panes[this.cameraPane];
    list.textContent = '';
    if (!pane || !pane.match) return;
    for (const e of pane.match.events) {
      if (!e.text) continue;
      const item = document.createElement('li');
      item.textContent = e.text;
      item.addEventListener('click', () => this.seek(e.time));
      list.appendChild(item);
    }
    if (!list.children.length) list.appendChild(document.createElement('li')).textContent = 'none';
  }

  seek(t, fromSlider) {
    this.time = Math.min(Math.max(t, 0), this.duration);
    if (!fromSlider) $('time').value = this.time;
    this.draw();
  }

  play(on) {
    this.playing = on && this.time < this.duration;
    $('play').innerHTML = this.playing ? '&#10074;&#10074;' : '&#9654;';
    if (!this.playing) return;
    let last = performance.now();
    const step = (now) => {
      if (!this.playing) return;
      this.seek(this.time + (now - last) / 1000 * Number($('speed').value));
      last = now;
      if (this.time >= this.duration) this.play(false);
      else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  /** Score and phase of a match at time t, from its events. */
  status(match, t) {
    const score = [0, 0];
    let phase = 'initial';
    for (const e of match.events) {
      if (e.time > t) break;
      if (e.type === 'goal') score[(e.credited || e.team) - 1] += 1;
      if (e.type === 'phase') phase = e.what;
    }
    return `${score[0]} : ${score[1]}, ${phase.toUpperCase()}`;
  }

  draw() {
    $('clock').textContent = `${this.time.toFixed(1)} s of ${this.duration.toFixed(0)} s`;
    this.panes.forEach((pane, p) => {
      const field = this.fields[p];
      if (!field.view) {
        field.status.textContent = 'no viewer data for this match';
        return;
      }
      field.view.draw(pane.match, this.time, p === this.cameraPane ? this.robot : -1);
      field.status.textContent = this.status(pane.match, this.time);
    });
    const pane = this.panes[this.cameraPane];
    this.camera.show(pane && pane.match, this.robot, this.time);
    this.timeline.setTime(this.time);
  }
}

window.addEventListener('DOMContentLoaded', () => {
  const parts = document.querySelectorAll('script.tessera-data'); // one JSON document, cut for the parser's sake
  window.tesseraViewer = new Viewer(JSON.parse(Array.from(parts, (e) => e.textContent).join('')));
  performance.mark('tessera-viewer-ready'); // how long the page took to open (the browser test reports it)
});
