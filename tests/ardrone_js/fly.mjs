// node-ar-drone (npm ar-drone 0.3.3, written by others for the real AR.Drone) flies the project's
// ardrone_emulator: take-off, forward, stop, land, a motor cut (the REF emergency bit), the
// emergency cleared with its own disableEmergency(), and land. Every step waits on navdata with
// a deadline. Prints one JSON line: each step's outcome and what navdata showed.
//   node fly.mjs AT_PORT NAVDATA_PORT
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const arDrone = require('ar-drone');

const [atPort, navPort] = process.argv.slice(2).map(Number);
if (!atPort || !navPort) {
  console.error('usage: node fly.mjs AT_PORT NAVDATA_PORT');
  process.exit(2);
}
const control = new arDrone.UdpControl({ ip: '127.0.0.1', port: atPort });
const navStream = new arDrone.UdpNavdataStream({ ip: '127.0.0.1', port: navPort });
const client = arDrone.createClient({ udpControl: control, udpNavdataStream: navStream });

let last = null;
let packets = 0;
client.on('navdata', (d) => {
  last = d;
  packets += 1;
});

// Resolves when cond(navdata) holds, rejects after timeoutMs.
function until(what, cond, timeoutMs) {
  return new Promise((resolve, reject) => {
    const started = Date.now();
    const poll = setInterval(() => {
      if (last && cond(last)) {
        clearInterval(poll);
        resolve(Date.now() - started);
      } else if (Date.now() - started > timeoutMs) {
        clearInterval(poll);
        reject(new Error(`${what}: not within ${timeoutMs} ms (last navdata: ${JSON.stringify(last && last.demo)})`));
      }
    }, 10);
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const state = (d) => d.demo && d.demo.controlState;
const flying = (d) => ['CTRL_HOVERING', 'CTRL_FLYING'].includes(state(d)) && d.droneState.flying === 1;

const result = { steps: {} };
function shutdown(code) {
  clearInterval(client._interval);
  clearTimeout(navStream._timer);  // else its re-request timer writes to a closed socket
  navStream.destroy();
  control.close();
  result.navdata_packets = packets;
  console.log(JSON.stringify(result));
  process.exit(code);
}

try {
  await until('navdata', (d) => d.demo !== undefined, 5000);
  result.steps.landed_at_start = state(last) === 'CTRL_LANDED';

  const hovering = new Promise((r) => client.takeoff(r));  // its callback: the next CTRL_HOVERING
  await Promise.race([hovering, sleep(10000).then(() => { throw new Error('takeoff: no hovering within 10 s'); })]);
  result.steps.takeoff = true;
  result.altitude_after_takeoff_m = last.demo.altitudeMeters;

  client.front(0.3);
  await sleep(1000);
  result.forward_speed_mm_s = last.demo.velocity.x;  // the body frame's x, mm/s
  client.stop();
  await until('hover after stop', (d) => Math.abs(d.demo.velocity.x) < 100, 5000);
  result.steps.forward_then_stop = result.forward_speed_mm_s > 100;

  const landed = new Promise((r) => client.land(r));  // its callback: the next CTRL_LANDED
  await Promise.race([landed, sleep(10000).then(() => { throw new Error('land: not landed within 10 s'); })]);
  result.steps.land = last.demo.altitudeMeters < 0.05;

  client.takeoff();
  await until('second takeoff', flying, 10000);
  // The motor cut: one REF with the emergency bit, through the client's own UdpControl.
  control.ref({ fly: true, emergency: true });
  control.flush();
  result.emergency_ms = await until('emergency', (d) => d.droneState.emergencyLanding === 1, 3000);
  result.steps.emergency = true;
  await until('motors off: on the ground', (d) => d.demo.altitudeMeters < 0.05, 5000);
  client.land();  // no take-off level while the emergency is cleared
  client.disableEmergency();  // holds the bit while navdata shows the emergency
  result.reset_ms = await until('emergency cleared', (d) => d.droneState.emergencyLanding === 0, 3000);
  result.steps.reset = state(last) === 'CTRL_LANDED' || state(last) === 'CTRL_DEFAULT';
  await until('landed after the reset', (d) => state(d) === 'CTRL_LANDED', 3000);
  result.steps.landed_after_reset = true;
  shutdown(Object.values(result.steps).every(Boolean) ? 0 : 1);
} catch (e) {
  result.error = e.message;
  shutdown(1);
}
