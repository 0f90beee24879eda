// FFD Lab's service worker (build/offline.ts writes it to the site's root as sw.js, with CACHE_VERSION and
// PRECACHE, every file of the built site, prepended). Install caches them all; activate deletes this site's
// older caches; a request for a precached file (or a navigation to the site's folder, which is index.html) is
// answered from the cache, so the page starts with the network gone. Everything else goes to the network as usual.
/* global CACHE_VERSION, PRECACHE */

const SCOPE = self.registration.scope;
// Caches belong to the origin, not to the scope: the name holds the scope, so two copies of the site on one
// server (two sub-paths) never delete each other's files.
const CACHE_PREFIX = `ffd-lab ${SCOPE} `;
const CACHE_NAME = CACHE_PREFIX + CACHE_VERSION;
const PRECACHED = new Set(PRECACHE.map((path) => new URL(path, SCOPE).href));
const INDEX = new URL('index.html', SCOPE).href;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE_NAME)
      // cache: 'reload' skips the HTTP cache, so a new version never caches an older file.
      .then((cache) => cache.addAll([...PRECACHED].map((url) => new Request(url, { cache: 'reload' }))))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((names) => Promise.all(names.filter((n) => n.startsWith(CACHE_PREFIX) && n !== CACHE_NAME).map((n) => caches.delete(n))))
      .then(() => self.clients.claim()),
  );
});

/** The cache key of a request: its URL without query or fragment when precached, index.html for the folder. */
function precachedKey(request) {
  if (request.method !== 'GET') return null;
  const url = new URL(request.url);
  url.search = '';
  url.hash = '';
  if (PRECACHED.has(url.href)) return url.href;
  return request.mode === 'navigate' && url.href === SCOPE ? INDEX : null;
}

self.addEventListener('fetch', (event) => {
  const key = precachedKey(event.request);
  if (key === null) return;
  event.respondWith(
    caches
      .open(CACHE_NAME)
      .then((cache) => cache.match(key))
      .then((hit) => hit ?? fetch(event.request)),
  );
});
