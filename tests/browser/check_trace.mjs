// Opens a trace page (trace/ writes DIR/index.html) in headless Chromium and checks what a reader
// relies on: every image loads, nothing is fetched from the network, the animation has more than
// one frame and plays (the GIF as shown changes over time), and the page says the episode
// failed and why. Writes a screenshot of the page.
//
//   node check_trace.mjs DIR/index.html SCREENSHOT.png
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { checker, openPage, imageStates, saveScreenshot } from './lib/browser.mjs';

const [pagePath, screenshot] = process.argv.slice(2);
if (!pagePath || !screenshot) {
  console.error('usage: node check_trace.mjs DIR/index.html SCREENSHOT.png');
  process.exit(2);
}

const { check, finish } = checker();

const { browser, page, offsite } = await openPage(pathToFileURL(resolve(pagePath)).href);
try {
  const images = await imageStates(page);
  const broken = images.filter((i) => !i.loaded).map((i) => i.src);
  check(images.length > 0, `the page shows images (${images.length})`);
  check(broken.length === 0, `every image loaded${broken.length ? ' (not: ' + broken.join(', ') + ')' : ''}`);
  check(offsite.length === 0, `nothing was fetched from the network${offsite.length ? ' (' + offsite.join(', ') + ')' : ''}`);

  // the GIF's frames, as Chromium's own decoder counts them
  const frameCount = await page.evaluate(async () => {
    const img = document.querySelector('img[src="episode.gif"]');
    if (!img) return 0;
    const data = await (await fetch(img.src)).arrayBuffer();
    const decoder = new ImageDecoder({ data, type: 'image/gif' });
    await decoder.tracks.ready;
    return decoder.tracks.selectedTrack.frameCount;
  });
  check(frameCount > 1, `the animation has ${frameCount} frames`);

  // it plays: snapshots of the shown GIF taken over a second differ
  const gif = page.locator('img[src="episode.gif"]');
  await gif.scrollIntoViewIfNeeded();
  const shots = new Set();
  for (let i = 0; i < 6; ++i) {
    shots.add((await gif.screenshot()).toString('base64'));
    await page.waitForTimeout(250);
  }
  check(shots.size > 1, `the animation plays (${shots.size} different snapshots of 6)`);

  const outcome = (await page.locator('#outcome').textContent()) ?? '';
  check(outcome.startsWith('failure: '), `the page gives the failure: "${outcome}"`);

  await saveScreenshot(page, screenshot);
} finally {
  await browser.close();
}
finish();
