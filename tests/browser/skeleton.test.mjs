// The subject page's skeleton (chapter V: both datasets' bones in one
// frame) is drawn when asked for.
import { check, coverage, ready, run, settledPixels } from './support.mjs';

run('skeleton', async ({ page, url, shot }) => {
  await page.goto(`${url}/subjects/subject901`);
  await page.locator('#show-skeleton').click();
  await ready(page, '#skeleton');
  check('the skeleton is drawn', coverage(await settledPixels(page, '#skeleton canvas', (p) => coverage(p) > 0.02)) > 0.02);
  await shot('skeleton', page.locator('#skeleton .stage'));
});
