// `npm run dev:phone`: the Vite dev server over HTTPS on the local network, so a phone can open
// it (DeviceMotion needs a secure context). Prints the address and a QR code to scan.
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import basicSsl from '@vitejs/plugin-basic-ssl';
import QRCode from 'qrcode';
import { createServer } from 'vite';

/** Non-internal IPv4 addresses of this machine (Wi-Fi / Ethernet first as the OS lists them). */
function lanAddresses() {
  const addresses = [];
  for (const entries of Object.values(os.networkInterfaces())) {
    for (const entry of entries ?? []) {
      if (entry.family === 'IPv4' && !entry.internal) addresses.push(entry.address);
    }
  }
  return addresses;
}

const server = await createServer({
  configFile: fileURLToPath(new URL('../web/vite.config.ts', import.meta.url)),
  plugins: [basicSsl({ name: 'twolinks-dev' })],
  server: { host: '0.0.0.0' },
});
await server.listen();

const address = server.httpServer?.address();
const port = typeof address === 'object' && address !== null ? address.port : server.config.server.port;
const hosts = lanAddresses();
if (hosts.length === 0) {
  console.log(`No LAN address found; the server listens on https://localhost:${port}/`);
} else {
  const url = `https://${hosts[0]}:${port}/`;
  console.log(`\nTwoLinks for your phone (same Wi-Fi): ${url}`);
  for (const other of hosts.slice(1)) console.log(`  also: https://${other}:${port}/`);
  console.log(await QRCode.toString(url, { type: 'terminal', small: true }));
  console.log(
    'The certificate is self-signed: on the phone, accept the warning ("Advanced" → proceed)\n' +
      'once. Then tap "Enable tilt" on iOS, or just tilt the phone on Android.\n' +
      'Press Ctrl+C to stop.',
  );
}
