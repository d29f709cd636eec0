/**
 * findings.html: a static page rendered at build time (scripts/vite-findings.ts); this shows
 * errors and lets the keyboard reach its wide tables.
 */
import { installGlobalErrorHandler } from '../notice';
import { offerOffline } from '../offline';
import { keepScrollersReachable } from '../scrollRegions';
offerOffline();

installGlobalErrorHandler();
keepScrollersReachable();
