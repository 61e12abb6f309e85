// Drives the web UI (`i2a serve`) in headless Chromium as a person would: picks
// visual_manipulation L1 seed 3, switches to pointing, clicks the dragged object and then the
// base at their true pixels (CLICKS, JSON [{row, col}, ...] of the top view), writes the
// program, runs it and sees success; then clicks them the other way round and sees a failure
// with its reason; an edited program that fails shows the interpreter's error at its line.
// Nothing may be fetched from anywhere but the server. Writes a screenshot of
// each outcome.
//
//   node check_web_ui.mjs http://127.0.0.1:PORT/ CLICKS SUCCESS.png FAILURE.png
import { checker, chooseEpisode, openPage, saveScreenshot } from './lib/browser.mjs';

const [url, clicksJson, successShot, failureShot] = process.argv.slice(2);
if (!url || !clicksJson || !successShot || !failureShot) {
  console.error('usage: node check_web_ui.mjs URL CLICKS SUCCESS.png FAILURE.png');
  process.exit(2);
}
const clicks = JSON.parse(clicksJson);

const { check, finish } = checker();

// an episode may take a while on a busy machine
const RUN_TIMEOUT = 300000;

const { browser, page, offsite } = await openPage(url, {
  allowedHost: new URL(url).host,
  viewport: { width: 1500, height: 1000 },
});
try {
  page.on('pageerror', (e) => check(false, `the page raised no error (${e.message})`));
  await chooseEpisode(page, { task: 'visual_manipulation', level: 'L1', seed: 3 });
  await page.selectOption('#modality', 'pointing');
  await page.waitForFunction(() => document.getElementById('instruction').value === 'Put this object into that one.');
  check(true, 'the pointing instruction is shown');
  const zoom = await page.evaluate(() => document.getElementById('top').clientWidth /
                                         document.getElementById('top').naturalWidth);

  // clicks the objects in `order`, writes the program, runs it and gives the outcome's text
  async function pointAndRun(order, shot) {
    await page.click('#clear');
    for (const c of order) {
      await page.click('#top', { position: { x: (c.col + 0.5) * zoom, y: (c.row + 0.5) * zoom } });
    }
    const markers = await page.$$eval('#markers .marker', (ms) => ms.map((m) => m.textContent));
    check(markers.join(',') === order.map((_, i) => String(i + 1)).join(','),
          `the clicks are numbered in order (${markers.join(', ')})`);
    await page.fill('#program', '');
    await page.click('#write');
    await page.waitForFunction(() => document.getElementById('program').value.includes('def main'));
    check(true, 'the writer\'s program is shown');
    await page.click('#run');
    // the outcome, or the error that refused the run
    await page.waitForFunction(() => /^(success|failure)/.test(document.getElementById('outcome').textContent) ||
                                     document.getElementById('error').textContent !== '',
                               null, { timeout: RUN_TIMEOUT });
    const refused = await page.textContent('#error');
    check(refused === '', `the run was accepted${refused ? ' (not: ' + refused + ')' : ''}`);
    const outcome = await page.textContent('#outcome');
    const actions = await page.$$eval('#actions li', (li) => li.length);
    const segmentations = await page.$$eval('#segmentations img', (i) => i.length);
    check(actions > 0, `the actions are listed (${actions})`);
    check(segmentations > 0, `the segmentation overlays are shown (${segmentations})`);
    const trace = await page.getAttribute('#trace-link', 'href');
    const traceStatus = await page.evaluate(async (href) => (await fetch(href)).status, trace);
    check(traceStatus === 200, `the trace page ${trace} is served (${traceStatus})`);
    await saveScreenshot(page, shot);
    return outcome;
  }

  const right = await pointAndRun(clicks, successShot);
  check(right === 'success', `pointing at the dragged object and then the base succeeds ("${right}")`);
  const wrong = await pointAndRun([...clicks].reverse(), failureShot);
  check(/^failure: \S/.test(wrong), `pointing the other way round fails with its reason ("${wrong}")`);

  // an edited program that fails shows the interpreter's error at its line
  await page.fill('#program', 'def main():\n    image = GetObsImage(obs)\n    return undefined_name\n');
  await page.click('#run');
  await page.waitForSelector('#program-listing tr.errline', { timeout: RUN_TIMEOUT });
  const errLine = await page.textContent('#program-listing tr.errline td.ln');
  const errText = await page.textContent('#program-error');
  check(errLine === '3' && errText.includes('NameError'),
        `the interpreter's error is shown at line ${errLine}: "${errText}"`);
  check(offsite.length === 0, `nothing was fetched from the network${offsite.length ? ' (' + offsite.join(', ') + ')' : ''}`);
} finally {
  await browser.close();
}
finish();
