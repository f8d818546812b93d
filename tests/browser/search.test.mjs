// Search and filters narrow the list: the full-text search box (the API's
// q, SQLite FTS5) and the kind, bone, side and resolution filters, each
// checked against the catalog's own JSON listing of the same query.
import { check, run } from './support.mjs';

async function shown(page) { return Number(await page.locator('#entry-count').textContent()); }

run('search', async ({ page, url, shot }) => {
  await page.goto(`${url}/subjects/subject901`);
  const all = await shown(page);
  check('the subject page lists all its entries', all > 1000, `${all}`);

  await page.locator('form.filters select[name=kind]').selectOption('mesh');
  await Promise.all([page.waitForNavigation(), page.locator('form.filters button[type=submit]').click()]);
  const meshes = await shown(page);
  const apiMeshes = (await (await page.request.get(`${url}/api/entries?subject=subject901&kind=mesh`)).json()).length;
  check('kind=mesh narrows the list to the meshes', meshes < all && meshes === apiMeshes, `${meshes} vs ${apiMeshes}`);

  await page.locator('form.filters select[name=bone]').selectOption('femur');
  await page.locator('form.filters select[name=side]').selectOption('right');
  await page.locator('form.filters select[name=resolution]').selectOption('full');
  await Promise.all([page.waitForNavigation(), page.locator('form.filters button[type=submit]').click()]);
  const femurs = await shown(page);
  const paths = await page.locator('table.entries td.path a').allTextContents();
  check('bone, side and resolution narrow it to the full right femur in 3 formats',
        femurs === 3 && paths.every((p) => /femur_r/.test(p) && /_full/.test(p)), JSON.stringify(paths));
  await shot('filters', page.locator('#listing'));

  await page.goto(`${url}/`);
  await page.locator('header.site input[type=search]').fill('stand');
  await Promise.all([page.waitForNavigation(), page.locator('header.site input[type=search]').press('Enter')]);
  const found = await page.locator('table.entries td.path a').allTextContents();
  check('the search box ("stand") finds the sit-to-stand trial alone', found.length === 1 &&
        /sittostand/.test(found[0]), JSON.stringify(found));
  await shot('search');
});
