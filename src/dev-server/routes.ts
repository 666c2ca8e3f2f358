// Routes the dev server adds; shared by the Node plugin and the page.
export const SAVE_ROUTE = '/__lab/save';
