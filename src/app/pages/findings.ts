/** findings.html: a static page rendered at build time (scripts/vite-findings.ts); this only shows errors. */
import { installGlobalErrorHandler } from '../notice';
import { offerOffline } from '../offline';
offerOffline();

installGlobalErrorHandler();
