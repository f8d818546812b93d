// What the browser tests share: a `vakhum serve` on a free loopback port
// over the synthetic subject's tree, Debian's chromium driven by
// playwright-core (web/node_modules, pinned in web/package-lock.json), the
// console watched for errors, screenshots under the build folder, and
// pixel statistics read back from the page's canvases and images.
//
// Environment (tests/CMakeLists.txt sets it): VAKHUM (the binary), VAKHUM_TREE
// (the subject's tree, catalogued), VAKHUM_BROWSER_OUT (screenshots),
// CHROMIUM (default /usr/bin/chromium), VAKHUM_WEB_MODULES (web/node_modules);
// VAKHUM_URL tests a server already running instead of starting one.
// Without chromium or node_modules a test is skipped (exit 77), except with
// CI=true, where that is a failure.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { createServer } from 'node:net';
import { createRequire } from 'node:module';
import path from 'node:path';

export const SKIP = 77;
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
const modules = process.env.VAKHUM_WEB_MODULES;
const out = process.env.VAKHUM_BROWSER_OUT || '.';

function skipOrFail(reason) {
  if (process.env.CI === 'true') {
    console.error(`FAIL (CI=true, a skip is a failure): ${reason}`);
    process.exit(1);
  }
  console.log(`SKIP: ${reason}`);
  process.exit(SKIP);
}

async function freePort() {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/// Starts `vakhum serve TREE --port P` and waits for the URL it prints.
async function startServer() {
  const port = await freePort();
  const server = spawn(process.env.VAKHUM, ['serve', process.env.VAKHUM_TREE, '--host', '127.0.0.1', '--port',
                                            String(port)], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`vakhum serve printed no URL in 120 s:\n${output}`)), 120000);
    const look = (chunk) => {
      output += chunk;
      const match = output.match(/http:\/\/[^\s/]+:\d+/);
      if (match) { clearTimeout(timer); resolve(match[0]); }
    };
    server.stdout.on('data', look);
    server.stderr.on('data', look);
    server.once('exit', (code) => reject(new Error(`vakhum serve exited (${code}):\n${output}`)));
  });
  return { server, url };
}

let failures = 0;
/// An assertion that reports and goes on, so that one run shows every failure.
export function check(what, ok, detail = '') {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${ok || !detail ? '' : `: ${detail}`}`);
  if (!ok) failures += 1;
  return ok;
}

/// Runs `body({ page, url, shot, errors })` against a fresh server and browser;
/// exits 0 when every check passed and the console had no error.
export async function run(name, body) {
  if (!existsSync(chromiumPath)) skipOrFail(`${chromiumPath} is missing (Debian chromium; scripts/setup.sh)`);
  if (!modules || !existsSync(path.join(modules, 'playwright-core'))) {
    skipOrFail(`${modules}/playwright-core is missing (npm ci --prefix web; scripts/setup.sh)`);
  }
  const { chromium } = createRequire(path.resolve(modules, 'x.js'))('playwright-core');
  mkdirSync(out, { recursive: true });
  // VAKHUM_URL: a server already running (debugging); else one of our own.
  const { server, url } = process.env.VAKHUM_URL ? { server: null, url: process.env.VAKHUM_URL }
                                                 : await startServer();
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ['--enable-unsafe-swiftshader', '--use-gl=angle', '--use-angle=swiftshader', '--no-sandbox'],
  });
  const errors = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    page.setDefaultTimeout(60000);
    page.on('console', (message) => { if (message.type() === 'error') errors.push(`console: ${message.text()}`); });
    page.on('pageerror', (error) => errors.push(`page: ${error.message}`));
    page.on('response', (response) => {
      if (response.status() >= 400) errors.push(`HTTP ${response.status()} ${response.url()}`);
    });
    const shot = async (file, locator = page) => {
      const where = path.join(out, `${name}-${file}.png`);
      await locator.screenshot({ path: where });
      console.log(`     screenshot ${where}`);
    };
    await body({ page, url, shot, errors });
    check('no console errors, page errors or failed requests', errors.length === 0, errors.join('\n     '));
  } catch (error) {
    check('the test ran to its end', false, error.stack || String(error));
  } finally {
    await browser.close();
    if (server) server.kill('SIGTERM');
  }
  process.exit(failures ? 1 : 0);
}

/// The pixels of a canvas or image on the page, drawn into a small 2D canvas:
/// { width, height, data: [r, g, b, a, ...] }.
export async function pixels(page, selector, width = 160, height = 120) {
  return page.evaluate(([s, w, h]) => {
    const source = document.querySelector(s);
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = h;
    const ctx = canvas.getContext('2d');
    ctx.drawImage(source, 0, 0, w, h);
    return { width: w, height: h, data: Array.from(ctx.getImageData(0, 0, w, h).data) };
  }, [selector, width, height]);
}

/// The pixels of `selector` once `accept(pixels)` holds and two captures 100 ms
/// apart are the same (the render has settled), polled for up to `timeout` ms:
/// under load a render takes longer than any fixed wait. After the timeout,
/// the last capture, so that the caller's check fails with its figure.
export async function settledPixels(page, selector, accept = () => true, timeout = 20000) {
  const deadline = Date.now() + timeout;
  let last = await pixels(page, selector);
  while (Date.now() < deadline) {
    await page.waitForTimeout(100);
    const next = await pixels(page, selector);
    if (accept(next) && difference(last, next, 0) === 0) return next;
    last = next;
  }
  return last;
}

/// The fraction of pixels that differ from the first (corner) pixel by more than `tolerance`.
export function coverage(image, tolerance = 24) {
  const d = image.data;
  let count = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > tolerance) count += 1;
  }
  return count / (d.length / 4);
}

/// The fraction of pixels that differ between two images of the same size.
export function difference(a, b, tolerance = 24) {
  let count = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const delta = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
                  Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (delta > tolerance) count += 1;
  }
  return count / (a.data.length / 4);
}

/// The fraction of coloured pixels (|r - g| + |g - b| large): an overlay's contour on a grey slice.
export function colouredFraction(image) {
  const d = image.data;
  let count = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (Math.abs(d[i] - d[i + 1]) + Math.abs(d[i + 1] - d[i + 2]) > 60) count += 1;
  }
  return count / (d.length / 4);
}

/// Waits until the element's data-state is "ready" (or fails on "error").
export async function ready(page, selector) {
  await page.waitForFunction((s) => {
    const e = document.querySelector(s);
    if (e && e.dataset.state === 'error') throw new Error(e.textContent);
    return e && e.dataset.state === 'ready';
  }, selector, { timeout: 90000 });
}

/// The id of the first catalog entry that passes the /api/entries query and `pick`.
export async function entryId(page, url, query, pick = () => true) {
  const response = await page.request.get(`${url}/api/entries?${query}`);
  const entries = (await response.json()).filter(pick);
  if (!entries.length) throw new Error(`no entry for ${query} and ${pick}`);
  return entries[0].id;
}
