// The site as the guide describes it: the home page's DOC and DATA sections
// list the subject and the documents; a project document renders from
// markdown (tables included); the subject page says what exists and shows
// the licence and how to cite from DOC/dataset_description.json.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { check, run } from './support.mjs';

run('home', async ({ page, url, shot }) => {
  await page.goto(`${url}/`);
  const subjects = await page.locator('#data a.subject').allTextContents();
  check('the home page lists subject901', subjects.includes('subject901'), JSON.stringify(subjects));
  const docs = await page.locator('#doc ul.docs a').allTextContents();
  check('the DOC section lists the project documents and the tree\'s DOC files',
        docs.length >= 15 && docs.some((d) => d.includes('dataset_description.json')), JSON.stringify(docs));
  await shot('home');

  await page.goto(`${url}/docs/pgd-format`);
  check('/docs/pgd-format renders the markdown, headings and tables',
        (await page.locator('article.document h1').count()) === 1 &&
        (await page.locator('article.document table').count()) >= 1);

  await page.locator('header.site a.brand').click();
  await page.locator('a.subject', { hasText: 'subject901' }).click();
  await page.waitForURL(/\/subjects\/subject901/);
  const description = JSON.parse(readFileSync(path.join(process.env.VAKHUM_TREE, 'DOC/dataset_description.json')));
  check('the subject page shows the licence of DOC/dataset_description.json',
        (await page.locator('#licence dd.license').textContent()) === description.License);
  check('and how to cite it', (await page.locator('#licence dd.cite').textContent()) === description.HowToAcknowledge);
  const ctRows = await page.locator('#ct tbody tr').count();
  check('CT: two datasets of three sequences', ctRows === 6, `${ctRows} rows`);
  check('bones by resolution: the right femur at full, medium and small',
        (await page.locator('#bones tr', { hasText: 'Femur, right' }).locator('td a').count()) === 9);
  check('FE levels of the right femur', (await page.locator('#fe tr', { hasText: 'Femur, right' }).locator('a').count()) >= 3);
  check('trials by task, raw and smoothed, registered',
        (await page.locator('#trials tr', { hasText: 'registered to subject902' }).locator('a').count()) === 2);
  check('simulations', (await page.locator('#simulations tbody tr').count()) === 4);
  await shot('subject');
});
