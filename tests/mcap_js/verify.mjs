// Reads an MCAP file the way Foxglove does: @mcap/core's indexed reader (needs chunks + summary
// with chunk indexes) and @foxglove/rosmsg2-serialization on the ros2msg schemas.
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { open } from "node:fs/promises";

const path = process.argv[2];
const fh = await open(path, "r");
const readable = {
  size: async () => BigInt((await fh.stat()).size),
  read: async (offset, length) => {
    const buf = Buffer.alloc(Number(length));
    await fh.read(buf, 0, Number(length), Number(offset));
    return new Uint8Array(buf.buffer, buf.byteOffset, buf.length);
  },
};
const reader = await McapIndexedReader.Initialize({ readable });
const readers = new Map();
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  readers.set(id, { topic: ch.topic, reader: new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })) });
}
const counts = {};
const last = {};
for await (const m of reader.readMessages()) {
  const r = readers.get(m.channelId);
  const msg = r.reader.readMessage(m.data);
  counts[r.topic] = (counts[r.topic] ?? 0) + 1;
  last[r.topic] = msg;
}
console.log(JSON.stringify({ profile: reader.header.profile, chunks: reader.chunkIndexes.length,
  messages: Number(reader.statistics.messageCount), counts,
  last_state_x: last["/uav/state"]?.pose.pose.position.x, last_r_s: last["/uav/safety_distance"]?.r_s,
  path_points: last["/uav/path"]?.poses.length, setpoint_x_sp: last["/uav/setpoint"]?.x_sp,
  target_x: last["/uav/target"]?.point.x }));
await fh.close();
