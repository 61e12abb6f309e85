// Headless Chromium for the browser tests of instruct2act's pages (trace pages, the web UI):
// Debian's chromium driven by playwright-core, offline. Every request that does not go to a
// file or to the page's own host is refused and recorded, so that a page that reaches out to
// the network fails its test.
//
//   import { openPage } from './lib/browser.mjs';
//   const { browser, page, offsite } = await openPage('file:///tmp/trace/index.html');
//   ...
//   await browser.close();
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

// CHROMIUM names the browser; else Debian's
export function chromiumPath() {
  for (const p of [process.env.CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser']) {
    if (p && existsSync(p)) return p;
  }
  return null;
}

// opens `url` in a fresh headless page; `allowedHost` is the one host it may reach (a local
// server), none for file pages
export async function openPage(url, { allowedHost = null, viewport = { width: 1280, height: 900 } } = {}) {
  const executablePath = chromiumPath();
  if (!executablePath) throw new Error('no chromium found (set CHROMIUM or install Debian\'s chromium)');
  const browser = await chromium.launch({
    executablePath,
    headless: true,
    // a trace page's GIF is read back by the page's own script in the test (ImageDecoder)
    args: ['--allow-file-access-from-files', '--disable-gpu'],
  });
  const page = await browser.newPage({ viewport });
  const offsite = [];
  await page.route('**/*', (route) => {
    const u = new URL(route.request().url());
    const local = u.protocol === 'file:' || u.protocol === 'data:' || (allowedHost && u.host === allowedHost);
    if (local) return route.continue();
    offsite.push(u.href);
    return route.abort();
  });
  await page.goto(url, { waitUntil: 'load' });
  return { browser, page, offsite };
}

// waits for the web UI to be ready, then chooses an episode in its form; leaving the seed field
// is what makes a browser say it changed, as when a person tabs away
export async function chooseEpisode(page, { task, level, seed }) {
  await page.waitForSelector('body[data-ready="yes"]');
  await page.selectOption('#task', task);
  await page.selectOption('#level', level);
  await page.fill('#seed', String(seed));
  await page.locator('#seed').blur();
}

// the whole page from its top, into `path`
export async function saveScreenshot(page, path) {
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path, fullPage: true });
  console.log(`wrote ${path}`);
}

// every <img> of the page: its src and whether it loaded (complete, naturalWidth > 0)
export async function imageStates(page) {
  return page.$$eval('img', (imgs) =>
    imgs.map((i) => ({ src: i.getAttribute('src'), loaded: i.complete && i.naturalWidth > 0 })));
}

// a test's checks: check(ok, what) prints each and remembers the failed ones; finish() ends the
// process with status 1 when any failed
export function checker() {
  const failures = [];
  const check = (ok, what) => {
    console.log(`${ok ? 'ok' : 'FAILED'}: ${what}`);
    if (!ok) failures.push(what);
  };
  const finish = () => {
    if (failures.length) {
      console.error(`error: ${failures.length} check(s) failed`);
      process.exit(1);
    }
  };
  return { check, finish };
}
