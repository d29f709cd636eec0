/**
 * pong.html: wiring only. src/app/pong builds the page from its parts (./pong/page.ts: the
 * session, the loop and the page's flow, the debugger, the controls, the hook); rules are in
 * src/sim/pong, drawing in src/render/pong.
 */
import { installGlobalErrorHandler } from '../notice';
import { offerOffline } from '../offline';
import { startPongPage } from '../pong/page';

offerOffline();
// Read before the page can rewrite its address (the physics switch does).
const search = location.search;
installGlobalErrorHandler();
startPongPage(document, search);
