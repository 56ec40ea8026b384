// What the browser tests (run.mjs) and the browser benchmark (bench.mjs)
// share: Chromium's flags for each backend, a static file server for a
// built site, and a fresh Chromium with its own profile.

import { chromium } from 'playwright-core';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

// Chromium as root in a sandbox-less container, with none of its background
// network traffic (this machine's network is closed).
export const COMMON_FLAGS = [
  '--headless', '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync',
];

export const CONFIGS = [
  {
    name: 'WebGPU',
    // --enable-unsafe-webgpu alone gives navigator.gpu a SwiftShader adapter, but
    // the headless compositor then cannot import WebGPU's shared images and the
    // canvas stays empty (with shared-image errors in the log). Running Vulkan
    // itself on SwiftShader, with ANGLE on SwiftShader too, lets the canvas
    // present frames; --disable-gpu must be left out or WebGPU is gone.
    flags: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'],
    backend: 'WebGPU',
  },
  {
    name: 'WebGL2',
    // Without --enable-unsafe-webgpu navigator.gpu exists but yields no
    // adapter: the app must detect that and fall back to WebGL2 (SwiftShader).
    flags: ['--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
    backend: 'WebGL2',
  },
  {
    name: 'no-GPU',
    // WebGL off and WebGPU without an adapter: the page must say so plainly.
    flags: ['--disable-3d-apis'],
    expectFailure: /needs WebGPU or WebGL2/,
  },
];

const CONTENT_TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.ttf': 'font/ttf',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.dds': 'application/octet-stream', '.txt': 'text/plain',
};

export function serve(root) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    const relative = decodeURIComponent(url.pathname).replace(/^\/+/, '') || 'index.html';
    const file = path.resolve(root, relative);
    if (!file.startsWith(path.resolve(root)) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': CONTENT_TYPES[path.extname(file)] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// A fresh Chromium of `config` with its own profile (local storage
// included); `options` are Playwright's (locale, viewport, touch, ...).
export async function launch(config, options) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'texel-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: [...COMMON_FLAGS, ...config.flags],
    viewport: { width: 1280, height: 720 },
    ...options,
  });
  const close = context.close.bind(context);
  context.close = async () => {
    await close();
    try {
      fs.rmSync(userDataDir, { recursive: true, force: true, maxRetries: 5, retryDelay: 200 });
    } catch (error) {
      console.log(`(could not remove ${userDataDir}: ${error.message})`);
    }
  };
  return context;
}

