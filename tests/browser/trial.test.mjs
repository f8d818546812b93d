// A trial's page: the animation's time advances while it plays, stands
// still when paused, the scrubber seeks, the bones view loads, and the
// joint-angle plots are drawn.
import { check, coverage, entryId, pixels, ready, run } from './support.mjs';

const time = async (page) => Number(await page.locator('#preview').getAttribute('data-time'));

run('trial', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=pgd&task=walking', (e) => !e.registered_to);
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  const t0 = await time(page);
  await page.waitForTimeout(1200);
  const t1 = await time(page);
  check('the animation time advances while playing', t1 > t0 + 0.2, `${t0} -> ${t1}`);
  check('the segments are drawn', coverage(await pixels(page, '#preview canvas')) > 0.01);
  await shot('segments', page.locator('#preview .stage'));

  await page.locator('#play').click();
  const p0 = await time(page);
  await page.waitForTimeout(600);
  check('pause stops it', Math.abs((await time(page)) - p0) < 1e-6);

  const duration = Number(await page.locator('#preview').getAttribute('data-duration'));
  await page.locator('#scrubber').evaluate((input) => {
    input.value = String(Number(input.max) / 2);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForTimeout(100);
  const seeked = await time(page);
  check('the scrubber seeks to the middle', Math.abs(seeked - duration / 2) < 0.02 * duration, `${seeked} of ${duration}`);

  await page.locator('#style').selectOption('1');
  await ready(page, '#preview');
  await page.waitForTimeout(300);
  check('the bones view keeps the time', Math.abs((await time(page)) - seeked) < 0.02 * duration);
  check('and draws the bones', coverage(await pixels(page, '#preview canvas')) > 0.01);
  await shot('bones', page.locator('#preview .stage'));
  await page.locator('#smoothed').check();
  await ready(page, '#preview');

  await page.waitForFunction(() => document.getElementById('angles').dataset.state);
  check('the joint angles are plotted', (await page.locator('#angles .uplot').count()) === 3);
  await shot('angles', page.locator('#angles'));
});
