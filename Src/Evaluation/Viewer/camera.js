// The chosen robot's camera at the slider's time, from its last sample before it (about one
// a second): the frame with the projected tiles, each tile's histogram seen beside the learned
// one at that index, and the OrientationPDF with the true heading, its mirror, the estimate and
// the peak; like the paper's Fig. 3 and the report's camera.png.
'use strict';

const pdfMarkers = [
  { key: 'truth', colour: '#1a9e1a', label: 'true', offset: 0 },
  { key: 'truth', colour: '#d33', label: 'mirror', offset: Math.PI },
  { key: 'estimate', colour: '#2a7fd4', label: 'estimate', offset: 0 },
  { key: 'peak', colour: '#d9a400', label: 'peak', offset: 0 },
];

function degrees(radians) { return radians * 180 / Math.PI; }

function normalize(angle) {
  let a = angle;
  while (a > Math.PI) a -= 2 * Math.PI;
  while (a <= -Math.PI) a += 2 * Math.PI;
  return a;
}

/** The last sample at or before t, else the first; null without samples. */
function sampleAt(samples, t) {
  if (!samples || !samples.length) return null;
  let best = samples[0];
  for (const s of samples) {
    if (s.time > t) break;
    best = s;
  }
  return best;
}

class CameraView {
  constructor(binColours) {
    this.binColours = binColours;
    this.imageCanvas = document.getElementById('camera-image');
    this.histogramCanvas = document.getElementById('histograms');
    this.pdfCanvas = document.getElementById('pdf');
    this.note = document.getElementById('camera-note');
    this.shown = undefined;
  }

  /** Robot `robot` of `match` at time t (s). */
  show(match, robot, t) {
    const sample = match ? sampleAt(match.samplesByRobot[robot], t) : null;
    const stale = sample !== null && t - sample.time > 1.5; // none taken since: penalized
    if (sample === this.shown && stale === this.stale) return;
    this.shown = sample;
    this.stale = stale;
    this.imageCanvas.dataset.sampleTime = sample ? sample.time.toFixed(3) : '';
    if (!sample) {
      this.note.textContent = 'No camera samples of this robot in this match.';
      for (const c of [this.imageCanvas, this.histogramCanvas, this.pdfCanvas])
        c.getContext('2d').clearRect(0, 0, c.width, c.height);
      return;
    }
    const r = match.robots[robot];
    this.note.textContent = (stale ? 'No sample since (penalized robots are not sampled). ' : '') +
      `Sample at ${sample.time.toFixed(1)} s (team ${r.team} #${r.number}): heading true ` +
      `${degrees(sample.truth).toFixed(1)}\u00b0, estimated ${degrees(sample.estimate).toFixed(1)}\u00b0` +
      (sample.pdf.length ? `, compass peak ${degrees(sample.peak).toFixed(1)}\u00b0` : ', no compass density') +
      `; ${sample.tiles.length} tiles visible, ${sample.tilesUsed} matched.`;
    this.drawImage(match, sample);
    this.drawHistograms(match, sample);
    this.drawPdf(sample);
  }

  drawImage(match, sample) {
    // Drawn at 640 px wide, so that the tiles' outlines stay sharp over the small JPEG.
    const canvas = this.imageCanvas, picture = new Image(), scale = 640 / sample.cameraWidth;
    canvas.width = 640;
    canvas.height = Math.round(sample.cameraHeight * scale);
    picture.onload = () => {
      if (this.shown !== sample) return; // a later sample is already on its way
      const ctx = canvas.getContext('2d');
      ctx.drawImage(picture, 0, 0, canvas.width, canvas.height);
      ctx.lineWidth = 2;
      ctx.font = '14px system-ui, sans-serif';
      for (const [index, ...corners] of sample.tiles) {
        const quad = corners.map((v) => v * scale);
        const colour = match.tileColours[index] || '#fff';
        ctx.strokeStyle = colour;
        ctx.beginPath();
        for (let k = 0; k < 4; ++k) ctx[k ? 'lineTo' : 'moveTo'](quad[2 * k], quad[2 * k + 1]);
        ctx.closePath();
        ctx.stroke();
        const cx = (quad[0] + quad[2] + quad[4] + quad[6]) / 4, cy = (quad[1] + quad[3] + quad[5] + quad[7]) / 4;
        ctx.fillStyle = colour;
        ctx.fillText(String(index), cx - 8, cy + 5);
      }
    };
    picture.src = 'data:image/jpeg;base64,' + sample.jpeg;
  }

  /** Bars in bin colours inside (x, y, w, h); the tallest possible for a share of fullScale. */
  drawHistogram(ctx, bins, x, y, w, h, fullScale) {
    const width = w / bins.length;
    bins.forEach((share, k) => {
      const height = Math.min(1, share / fullScale) * h;
      ctx.fillStyle = this.binColours[k];
      ctx.fillRect(x + k * width, y + h - height, Math.max(1, width - 1), height);
    });
  }

  drawHistograms(match, sample) {
    const canvas = this.histogramCanvas, cellWidth = 128, cellHeight = 80, perRow = 5;
    const order = sample.tiles.map((_, k) => k).reverse(); // left to right in the image
    canvas.width = cellWidth * perRow;
    canvas.height = Math.max(1, Math.ceil(order.length / perRow)) * cellHeight;
    const ctx = canvas.getContext('2d');
    ctx.fillStyle = '#464646';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.font = '11px system-ui, sans-serif';
    order.forEach((k, n) => {
      const x = (n % perRow) * cellWidth + 3, y = Math.floor(n / perRow) * cellHeight + 3;
      const index = sample.tiles[k][0], seen = sample.seen[k], learned = sample.learned[k];
      const colour = match.tileColours[index] || '#fff';
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.strokeRect(x, y, cellWidth - 6, cellHeight - 6);
      ctx.fillStyle = colour;
      ctx.fillText(String(index), x + 4, y + 13);
      const bars = (cellWidth - 18) / 2, top = y + 18, height = cellHeight - 28;
      const fullScale = Math.max(0.05, ...seen, ...learned); // one scale for both, so they compare
      this.drawHistogram(ctx, seen, x + 4, top, bars, height, fullScale);
      if (learned.length) this.drawHistogram(ctx, learned, x + 10 + bars, top, bars, height, fullScale);
      else {
        ctx.fillStyle = '#ddd';
        ctx.fillText('not learned', x + 10 + bars, top + height / 2);
      }
    });
  }

  drawPdf(sample) {
    const canvas = this.pdfCanvas, w = 640, h = 170, left = 30, right = 10, top = 46, bottom = 18;
    canvas.width = w;
    canvas.height = h;
    const ctx = canvas.getContext('2d');
    ctx.fillStyle = '#464646';
    ctx.fillRect(0, 0, w, h);
    const plotWidth = w - left - right, plotHeight = h - top - bottom;
    const xOf = (radians) => left + (degrees(normalize(radians)) + 180) / 360 * plotWidth;
    ctx.strokeStyle = '#888';
    ctx.strokeRect(left, top, plotWidth, plotHeight);
    ctx.fillStyle = '#ddd';
    ctx.font = '11px system-ui, sans-serif';
    for (const d of [-180, -90, 0, 90, 180]) ctx.fillText(String(d), xOf(d * Math.PI / 180) - 8, h - 4);
    if (sample.pdf.length) {
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      for (let d = -180; d < 180; ++d) {
        const v = sample.pdf[(d + 360) % 360];
        const x = left + (d + 180) / 360 * plotWidth, y = top + plotHeight * (1 - v);
        ctx[d === -180 ? 'moveTo' : 'lineTo'](x, y);
      }
      ctx.stroke();
    } else {
      ctx.fillText('no valid density in this frame', left + 8, top + plotHeight / 2);
    }
    pdfMarkers.forEach((m, row) => {
      if (m.key === 'peak' && !sample.pdf.length) return;
      const x = xOf(sample[m.key] + m.offset);
      ctx.strokeStyle = ctx.fillStyle = m.colour;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + plotHeight);
      ctx.stroke();
      ctx.fillText(m.label, Math.min(x + 3, w - right - 50), 12 + 10 * row); // a row a marker: they may coincide
    });
  }
}
