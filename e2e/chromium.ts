/** The e2e suite starts Chromium exactly as the `vizstream snapshot` command does. */
export { chromiumArgs, chromiumPath } from '../apps/server/src/cli/chromium.ts';
