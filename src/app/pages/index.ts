/**
 * index.html: a static page; this shows a visible notice if anything on it throws or rejects
 * (rather than failing silently), like the other pages.
 */
import { installGlobalErrorHandler } from '../notice';
import { offerOffline } from '../offline';
offerOffline();

installGlobalErrorHandler();
