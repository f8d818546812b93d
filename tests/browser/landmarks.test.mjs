// A landmark file's page draws its points and anatomical frames on the bones.
import { check, coverage, entryId, pixels, ready, run } from './support.mjs';

run('landmarks', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=landmarks&side=right',
                           (e) => e.dataset === 1);
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  await page.waitForTimeout(500);
  check('the landmarks and bones are drawn', coverage(await pixels(page, '#preview canvas')) > 0.02);
  await shot('landmarks', page.locator('#preview .stage'));
});
