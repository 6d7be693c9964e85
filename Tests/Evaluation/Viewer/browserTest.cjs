// The match viewer in a real browser: opens report.html in Debian's headless Chromium through
// playwright-core, fails on any script error, checks that moving the time slider moves the
// robots on the field and that the camera panel shows a sample, and saves a screenshot.
// usage: node browserTest.cjs REPORT.html SCREENSHOT.png NODE_MODULES_DIR  (Chromium: $TESSERA_CHROMIUM or
// /usr/bin/chromium; browserTest.sh skips the test where there is none)
'use strict';
const fs = require('fs');
const path = require('path');

const [report, screenshot, modules] = process.argv.slice(2);
const chromiumPath = process.env.TESSERA_CHROMIUM || '/usr/bin/chromium';
let chromium;
try {
  ({ chromium } = require(path.join(modules, 'playwright-core')));
} catch (e) {
  console.error(`playwright-core not in ${modules}: run Util/fetchViewerPackages.sh (Make/setup.sh does)`);
  process.exit(1);
}

function fail(message) {
  console.error('FAIL: ' + message);
  process.exitCode = 1;
}

(async () => {
  const userData = fs.mkdtempSync(path.join(require('os').tmpdir(), 'tessera-chromium-'));
  const browser = await chromium.launchPersistentContext(userData, {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 1400, height: 1000 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  const errors = [];
  try {
    const page = browser.pages()[0] || (await browser.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push('network: ' + r.url()); });

    const start = Date.now();
    await page.goto('file://' + path.resolve(report), { waitUntil: 'load' });
    await page.waitForFunction(() => document.querySelector('canvas.field') &&
      document.querySelector('canvas.field').dataset.robots !== undefined, null, { timeout: 15000 });
    const ready = await page.evaluate(() => {
      const [mark] = performance.getEntriesByName('tessera-viewer-ready');
      const [navigation] = performance.getEntriesByType('navigation');
      return { ready: mark ? mark.startTime : NaN, parsed: navigation.domInteractive };
    });
    console.log(`opened ${report} (${(fs.statSync(report).size / 1e6).toFixed(2)} MB): viewer ready ` +
      `${ready.ready.toFixed(0)} ms after the navigation began (HTML parsed at ${ready.parsed.toFixed(0)} ms); ` +
      `${Date.now() - start} ms with the test's waiting`);

    const robots = () => page.$eval('canvas.field', (c) => JSON.parse(c.dataset.robots));
    const before = await robots();
    if (!before.length) fail('no robots drawn on the field');
    const slider = page.locator('#time');
    const box = await slider.boundingBox();
    await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2); // a user's click on the slider
    const time = Number(await slider.inputValue());
    const after = await robots();
    const moved = before.some((p, i) => after[i] && Math.hypot(p[0] - after[i][0], p[1] - after[i][1]) > 1);
    console.log(`slider to ${time} s: robots drawn at ${JSON.stringify(before)} -> ${JSON.stringify(after)}`);
    if (!(time > 0)) fail('the slider did not move');
    if (!moved) fail('moving the slider did not move the robots');
    await page.waitForFunction(() => document.getElementById('camera-image').dataset.sampleTime !== '');
    const sampleTime = Number(await page.$eval('#camera-image', (c) => c.dataset.sampleTime));
    if (!(sampleTime <= time + 1e-6)) fail(`camera sample at ${sampleTime} s is after the slider's ${time} s`);
    const charts = await page.$$eval('.uplot', (c) => c.length);
    if (!charts) fail('no timeline charts');
    const tables = await page.$$eval('#tables table', (t) => t.length);
    if (!tables) fail('no summary tables');
    await page.waitForTimeout(200); // the camera's JPEG decodes asynchronously
    await page.screenshot({ path: screenshot, fullPage: true });
    console.log(`camera sample at ${sampleTime} s; ${charts} charts, ${tables} tables`);
    console.log(`screenshot: ${path.resolve(screenshot)}`);
  } catch (e) {
    fail(e.message);
  } finally {
    for (const e of errors) fail('script error: ' + e);
    await browser.close();
    fs.rmSync(userData, { recursive: true, force: true });
  }
})().catch((e) => {
  fail(e.stack || String(e));
});
