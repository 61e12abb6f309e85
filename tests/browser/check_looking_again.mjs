// Drives the web UI (`i2a serve` asking a stand-in writer, web_looking_again_test.sh) in
// headless Chromium: runs visual_manipulation L1 seed 2 with an empty editor, so the writer
// writes; its first program's verify() says not done, and the page must show, beside the
// program, that answer's checks (with the masks they compared), its verdict and reason, the
// replan's message, answer 2's verdict of done, both answers' programs and the success.
// Nothing may be fetched from anywhere but the server. Writes a screenshot.
//
//   node check_looking_again.mjs http://127.0.0.1:PORT/ SHOT.png
import { checker, chooseEpisode, openPage, saveScreenshot } from './lib/browser.mjs';

const [url, shot] = process.argv.slice(2);
if (!url || !shot) {
  console.error('usage: node check_looking_again.mjs URL SHOT.png');
  process.exit(2);
}

const { check, finish } = checker();

// an episode may take a while on a busy machine
const RUN_TIMEOUT = 300000;
const WHY = 'the dragged object is not in the base';

const { browser, page, offsite } = await openPage(url, {
  allowedHost: new URL(url).host,
  viewport: { width: 1500, height: 1000 },
});
try {
  page.on('pageerror', (e) => check(false, `the page raised no error (${e.message})`));
  await chooseEpisode(page, { task: 'visual_manipulation', level: 'L1', seed: 2 });
  await page.waitForFunction(() => document.getElementById('instruction').value !== '');
  await page.fill('#program', '');
  await page.click('#run');
  await page.waitForFunction(() => /^(success|failure)/.test(document.getElementById('outcome').textContent) ||
                                   document.getElementById('error').textContent !== '',
                             null, { timeout: RUN_TIMEOUT });
  const refused = await page.textContent('#error');
  check(refused === '', `the run was accepted${refused ? ' (not: ' + refused + ')' : ''}`);
  const outcome = await page.textContent('#outcome');
  check(outcome === 'success', `the episode succeeds after the replan ("${outcome}")`);

  const answer = (n) => `#looking .answer[data-attempt="${n}"]`;
  const checks1 = await page.$$eval(`${answer(1)} li.check`, (li) => li.map((l) => l.textContent));
  check(checks1.some((t) => t.startsWith('IsInside: ')),
        `answer 1's checks are listed with what they looked at and decided (${JSON.stringify(checks1)})`);
  const overlays = await page.$$eval(`${answer(1)} li.check img`,
                                     (imgs) => imgs.filter((i) => i.complete && i.naturalWidth > 0).length);
  check(overlays > 0, `the masks a check compared are shown (${overlays})`);
  const unmet = await page.textContent(`${answer(1)} .verdict.unmet`).catch(() => '');
  check(unmet === `verify(): not done: ${WHY}`, `answer 1's verdict and reason are shown ("${unmet}")`);
  const seen = await page.$$eval(`${answer(1)} ul.seen li`, (li) => li.length);
  check(seen > 0, `what the robot saw when it said not done is listed (${seen} objects)`);
  const replan = await page.textContent(`${answer(1)} pre.replan`).catch(() => '');
  check(replan.includes(WHY), `the replan's message is shown with the reason (${replan.length} characters)`);
  const done = await page.textContent(`${answer(2)} .verdict.done`).catch(() => '');
  check(done.startsWith('verify(): done'), `answer 2's verdict is done ("${done}")`);
  const programs = await page.$$eval('#looking pre.answer-program', (p) => p.map((x) => x.textContent));
  check(programs.length === 2 && programs.every((p) => p.includes('def verify')),
        `both answers' programs are listed (${programs.length})`);
  // the looking again sits beside the program, in its column
  const beside = await page.evaluate(() =>
    document.getElementById('looking').closest('.col') === document.getElementById('program').closest('.col'));
  check(beside, 'the looking again is shown beside the program');
  check(offsite.length === 0, `nothing was fetched from the network${offsite.length ? ' (' + offsite.join(', ') + ')' : ''}`);
  await saveScreenshot(page, shot);
} finally {
  await browser.close();
}
finish();
