// An FE mesh's page: coloured by E with a colour bar (min below max), by
// material with its swatches (or, for many materials, their E ramp), and the level switcher leads to the other levels.
import { check, coverage, entryId, ready, run, settledPixels } from './support.mjs';

run('fe', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=fe&level=2');
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  check('the FE surface is drawn', coverage(await settledPixels(page, '#preview canvas', (p) => coverage(p) > 0.02)) > 0.02);
  const bar = page.locator('#colour-bar');
  check('a colour bar is shown', await bar.isVisible());
  const labels = (await bar.locator('.labels span').allTextContents()).map(Number);
  check('its labels run from max down to min', labels.length === 3 && labels[0] > labels[2], JSON.stringify(labels));
  check('it names E in MPa', /E \(MPa\)/.test(await bar.locator('.title').textContent()));
  await shot('E', page.locator('#preview .stage'));

  await page.locator('#colour').selectOption('material');
  await ready(page, '#preview');
  await page.waitForTimeout(300);
  check('by material the bar says so, with swatches or the E ramp of the materials',
        /Material/.test(await bar.locator('.title').textContent()) &&
        ((await bar.locator('.swatch').count()) > 1 || (await bar.locator('.ramp').count()) === 1));
  await shot('material', page.locator('#preview .stage'));

  const levels = page.locator('#levels a.level');
  check('the level switcher offers the other levels', (await levels.count()) >= 1);
  const target = await levels.first().textContent();
  await Promise.all([page.waitForNavigation(), levels.first().click()]);
  check(`the switcher opens level ${target}`, (await page.locator('#levels strong').textContent()) === target);
  await ready(page, '#preview');
});
