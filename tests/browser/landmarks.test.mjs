// A landmark file's page draws its points and anatomical frames on the bones.
import { check, coverage, entryId, ready, run, settledPixels } from './support.mjs';

run('landmarks', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=landmarks&side=right',
                           (e) => e.dataset === 1);
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  check('the landmarks and bones are drawn', coverage(await settledPixels(page, '#preview canvas', (p) => coverage(p) > 0.02)) > 0.02);
  await shot('landmarks', page.locator('#preview .stage'));
});
