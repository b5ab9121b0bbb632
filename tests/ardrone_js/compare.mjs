// node-ar-drone as the oracle of the driver's wire side (oracle_vectors.cpp prints the driver's):
//  - AT commands: node-ar-drone's AtCommandCreator writes the same intents; PCMD must agree
//    argument for argument (flags, roll, pitch, gaz, yaw as float bits); REF must agree on the
//    take-off (9) and emergency (8) bits. node-ar-drone leaves out the developer guide's
//    always-set bits 18, 20, 22, 24, 28 that the driver sends (290717696); the drone ignores them.
//  - navdata: node-ar-drone's parseNavdata reads the bytes the driver tests use, and must agree
//    with the driver's /uav/drone_status field for field.
// Prints one JSON line with the comparisons; exits 1 on any disagreement.
//   node compare.mjs < vectors.json
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';

const require = createRequire(import.meta.url);
const AtCommandCreator = require('ar-drone/lib/control/AtCommandCreator');
const parseNavdata = require('ar-drone/lib/navdata/parseNavdata');

const ours = JSON.parse(readFileSync(0, 'utf8'));
const at = new AtCommandCreator();
const pcmd = (o) => at.pcmd(o).serialize(1);  // AtCommand.serialize(sequenceNumber): the wire string
const theirs = {
  takeoff: at.ref({ fly: true }).serialize(1),
  land: at.ref({ fly: false }).serialize(1),
  emergency: at.ref({ emergency: true }).serialize(1),
  hover: pcmd({}),
  'front_0.5': pcmd({ front: 0.5 }),
  'back_0.25': pcmd({ back: 0.25 }),
  'left_0.4': pcmd({ left: 0.4 }),
  'right_0.1': pcmd({ right: 0.1 }),
  'up_0.2': pcmd({ up: 0.2 }),
  'down_0.6': pcmd({ down: 0.6 }),
  'clockwise_0.3': pcmd({ clockwise: 0.3 }),
  'counterClockwise_0.7': pcmd({ counterClockwise: 0.7 }),
  'front_0.5_left_0.4_up_0.2': pcmd({ front: 0.5, left: 0.4, up: 0.2 }),
};
const split = (s) => {
  const m = /^AT\*([A-Z]+)=(\d+)((?:,[^,\r]*)*)\r$/.exec(s);
  if (!m) throw new Error(`not an AT command: ${JSON.stringify(s)}`);
  return { name: m[1], args: m[3].split(',').slice(1) };
};
const failures = [];
const at_results = {};
for (const [intent, mine] of Object.entries(ours.at)) {
  const a = split(mine);
  const b = split(theirs[intent]);
  let same;
  if (a.name === 'REF') {
    const bits = (v) => Number(v) & ((1 << 8) | (1 << 9));
    same = b.name === 'REF' && bits(a.args[0]) === bits(b.args[0]) && (Number(a.args[0]) & 0x11540000) === 0x11540000;
  } else {
    same = a.name === b.name && a.args.join(',') === b.args.join(',');
  }
  at_results[intent] = same;
  if (!same) failures.push(`${intent}: driver ${JSON.stringify(mine)} vs node-ar-drone ${JSON.stringify(theirs[intent])}`);
}
const CONTROL_STATES = ['CTRL_DEFAULT', 'CTRL_INIT', 'CTRL_LANDED', 'CTRL_FLYING', 'CTRL_HOVERING', 'CTRL_TEST',
  'CTRL_TRANS_TAKEOFF', 'CTRL_TRANS_GOTOFIX', 'CTRL_TRANS_LANDING', 'CTRL_TRANS_LOOPING'];
const near = (x, y) => Math.abs(x - y) <= 1e-4 * Math.max(1, Math.abs(y));
let navdata_fields = 0;
ours.navdata.forEach((mine, k) => {
  const d = parseNavdata(Buffer.from(mine.hex, 'hex'));
  const checks = {
    published: mine.published === 1,
    state: CONTROL_STATES[mine.state] === d.demo.controlState,
    emergency: mine.emergency === (d.droneState.emergencyLanding === 1),
    battery_percent: near(mine.battery_percent, d.demo.batteryPercentage),
    pitch_deg: near(mine.pitch_deg, d.demo.frontBackDegrees),
    roll_deg: near(mine.roll_deg, d.demo.leftRightDegrees),
    yaw_deg: near(mine.yaw_deg, d.demo.clockwiseDegrees),
    altitude_m: near(mine.altitude_m, d.demo.altitudeMeters),
    vx_m_s: near(mine.vx_m_s, d.demo.velocity.x / 1000),  // node-ar-drone leaves mm/s as they are
    vy_m_s: near(mine.vy_m_s, d.demo.velocity.y / 1000),
    sequence: mine.sequence === d.sequenceNumber,
  };
  for (const [field, ok] of Object.entries(checks)) {
    navdata_fields += 1;
    if (!ok) failures.push(`navdata ${k} ${field}: driver ${JSON.stringify(mine[field])}, node-ar-drone read ${JSON.stringify(d.demo)} ${JSON.stringify(d.droneState.emergencyLanding)}`);
  }
});
console.log(JSON.stringify({ at: at_results, navdata_cases: ours.navdata.length, navdata_fields, failures }));
process.exit(failures.length === 0 ? 0 : 1);
