//! A small streaming MCAP writer for fixed, few channels: messages go into a reused chunk buffer
//! as plain bytes, each full chunk is compressed in one zstd call, and the file gets everything a
//! seeking reader uses (message indexes after each chunk, summary section with schemas,
//! channels, statistics, chunk, attachment and metadata indexes, summary offsets) and all four
//! CRCs (chunk, attachment, data section, summary).
//!
//! Why not the `mcap` crate's writer: it costs about 0.5 µs per message (CRC and index
//! bookkeeping per field, one compressor call per record), more than a simulation step of a long
//! run; here a message is a 31-byte header and its payload copied into a `Vec` plus one index
//! entry. Record layouts follow the MCAP specification (<https://mcap.dev/spec>, major version
//! 0); the files are read back by the `mcap` crate and the official Python reader in the tests.

use std::collections::BTreeMap;
use std::io::{self, Write};

/// MCAP magic, at both ends of the file.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";

/// Record opcodes (MCAP specification).
mod op {
    pub const HEADER: u8 = 0x01;
    pub const FOOTER: u8 = 0x02;
    pub const SCHEMA: u8 = 0x03;
    pub const CHANNEL: u8 = 0x04;
    pub const MESSAGE: u8 = 0x05;
    pub const CHUNK: u8 = 0x06;
    pub const MESSAGE_INDEX: u8 = 0x07;
    pub const CHUNK_INDEX: u8 = 0x08;
    pub const ATTACHMENT: u8 = 0x09;
    pub const ATTACHMENT_INDEX: u8 = 0x0A;
    pub const STATISTICS: u8 = 0x0B;
    pub const METADATA: u8 = 0x0C;
    pub const METADATA_INDEX: u8 = 0x0D;
    pub const SUMMARY_OFFSET: u8 = 0x0E;
    pub const DATA_END: u8 = 0x0F;
}

/// Bytes of a message record before its payload: opcode, length, channel id, sequence, log and
/// publish time.
const MESSAGE_HEADER_LEN: usize = 1 + 8 + 2 + 4 + 8 + 8;

/// Little-endian field encoders of the MCAP record bodies.
trait Put {
    fn u16(&mut self, v: u16);
    fn u32(&mut self, v: u32);
    fn u64(&mut self, v: u64);
    /// `uint32` byte length, then the UTF-8 bytes.
    fn string(&mut self, s: &str);
    /// `Map<string, string>`: `uint32` byte length of the entries, then key and value strings.
    fn string_map(&mut self, m: &BTreeMap<String, String>);
    /// `Map<uint16, uint64>` (channel id to a count or an offset), keys ascending.
    fn id_map(&mut self, m: &[(u16, u64)]);
}

impl Put for Vec<u8> {
    fn u16(&mut self, v: u16) {
        self.extend_from_slice(&v.to_le_bytes());
    }
    fn u32(&mut self, v: u32) {
        self.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.extend_from_slice(&v.to_le_bytes());
    }
    fn string(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.extend_from_slice(s.as_bytes());
    }
    fn string_map(&mut self, m: &BTreeMap<String, String>) {
        let len: usize = m.iter().map(|(k, v)| 8 + k.len() + v.len()).sum();
        self.u32(len as u32);
        for (k, v) in m {
            self.string(k);
            self.string(v);
        }
    }
    fn id_map(&mut self, m: &[(u16, u64)]) {
        self.u32((m.len() * 10) as u32);
        for &(id, v) in m {
            self.u16(id);
            self.u64(v);
        }
    }
}

struct SchemaEntry {
    id: u16,
    name: String,
    encoding: String,
    data: Vec<u8>,
}

struct ChannelEntry {
    id: u16,
    schema_id: u16,
    topic: String,
    message_encoding: String,
}

/// One written chunk, for its chunk index record.
struct ChunkEntry {
    start_time: u64,
    end_time: u64,
    offset: u64,
    length: u64,
    /// Offset of each channel's message index record (channels with messages in the chunk).
    message_index_offsets: Vec<(u16, u64)>,
    message_index_length: u64,
    compressed_size: u64,
    uncompressed_size: u64,
}

struct AttachmentEntry {
    offset: u64,
    length: u64,
    log_time: u64,
    create_time: u64,
    data_size: u64,
    name: String,
    media_type: String,
}

/// The MCAP writer: see the module docs. Channels get ids 1, 2, … in the order added; messages
/// must be written to added channels.
pub struct ChunkedMcapWriter<W: Write> {
    out: W,
    /// Bytes written to `out` so far (the offset of the next record).
    position: u64,
    /// CRC of the data section so far, then of the summary section.
    crc: crc32fast::Hasher,
    /// Uncompressed records of the open chunk.
    chunk: Vec<u8>,
    /// log_time range of the open chunk.
    chunk_times: Option<(u64, u64)>,
    /// Per channel (index = id − 1): `(log_time, offset in the chunk)` of its messages in the
    /// open chunk.
    message_indexes: Vec<Vec<(u64, u64)>>,
    /// Compressed chunk (reused).
    compressed: Vec<u8>,
    compressor: zstd::bulk::Compressor<'static>,
    /// Uncompressed chunk size at which the chunk is written \[bytes\].
    chunk_size: usize,
    /// Record body being built (cold records, message index records).
    scratch: Vec<u8>,
    schemas: Vec<SchemaEntry>,
    channels: Vec<ChannelEntry>,
    message_counts: Vec<u64>,
    message_times: Option<(u64, u64)>,
    chunks: Vec<ChunkEntry>,
    attachments: Vec<AttachmentEntry>,
    /// `(offset, length, name)` of each metadata record.
    metadata: Vec<(u64, u64, String)>,
}

impl<W: Write> ChunkedMcapWriter<W> {
    /// Writes the magic and the header record (`profile`, `library`) to `out`; chunks are
    /// written when their uncompressed records reach `chunk_size` bytes, compressed with zstd at
    /// `zstd_level`.
    pub fn new(
        out: W,
        profile: &str,
        library: &str,
        chunk_size: usize,
        zstd_level: i32,
    ) -> io::Result<Self> {
        let mut w = ChunkedMcapWriter {
            out,
            position: 0,
            crc: crc32fast::Hasher::new(),
            chunk: Vec::with_capacity(chunk_size + 4096),
            chunk_times: None,
            message_indexes: Vec::new(),
            compressed: Vec::new(),
            compressor: zstd::bulk::Compressor::new(zstd_level)?,
            chunk_size,
            scratch: Vec::with_capacity(4096),
            schemas: Vec::new(),
            channels: Vec::new(),
            message_counts: Vec::new(),
            message_times: None,
            chunks: Vec::new(),
            attachments: Vec::new(),
            metadata: Vec::new(),
        };
        w.emit(MAGIC)?;
        w.record(op::HEADER, |b| {
            b.string(profile);
            b.string(library);
        })?;
        Ok(w)
    }

    /// Writes `bytes` to the output, counting and checksumming them.
    fn emit(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.out.write_all(bytes)?;
        self.crc.update(bytes);
        self.position += bytes.len() as u64;
        Ok(())
    }

    /// Writes a record outside chunks whose body `body` builds; returns its offset and length.
    fn record(&mut self, opcode: u8, body: impl FnOnce(&mut Vec<u8>)) -> io::Result<(u64, u64)> {
        let mut scratch = std::mem::take(&mut self.scratch);
        scratch.clear();
        scratch.push(opcode);
        scratch.u64(0);
        body(&mut scratch);
        let len = (scratch.len() - 9) as u64;
        scratch[1..9].copy_from_slice(&len.to_le_bytes());
        let offset = self.position;
        let result = self.emit(&scratch);
        let length = scratch.len() as u64;
        self.scratch = scratch;
        result.map(|()| (offset, length))
    }

    /// Writes one summary group: a record `opcode` per item (`body` writes its fields) and, when
    /// there is any, the group's `(opcode, start, length)` for the summary offsets.
    fn group<T>(
        &mut self,
        opcode: u8,
        items: &[T],
        groups: &mut Vec<(u8, u64, u64)>,
        body: impl Fn(&mut Vec<u8>, &T),
    ) -> io::Result<()> {
        let start = self.position;
        for item in items {
            self.record(opcode, |b| body(b, item))?;
        }
        if !items.is_empty() {
            groups.push((opcode, start, self.position - start));
        }
        Ok(())
    }

    /// Adds a schema (written at once); returns its id (1, 2, …).
    pub fn add_schema(&mut self, name: &str, encoding: &str, data: &[u8]) -> io::Result<u16> {
        let entry = SchemaEntry {
            id: self.schemas.len() as u16 + 1,
            name: name.to_string(),
            encoding: encoding.to_string(),
            data: data.to_vec(),
        };
        self.record(op::SCHEMA, |b| schema_body(b, &entry))?;
        let id = entry.id;
        self.schemas.push(entry);
        Ok(id)
    }

    /// Adds a channel of `schema_id` without channel metadata (written at once); returns its id
    /// (1, 2, …).
    pub fn add_channel(
        &mut self,
        schema_id: u16,
        topic: &str,
        message_encoding: &str,
    ) -> io::Result<u16> {
        let entry = ChannelEntry {
            id: self.channels.len() as u16 + 1,
            schema_id,
            topic: topic.to_string(),
            message_encoding: message_encoding.to_string(),
        };
        self.record(op::CHANNEL, |b| channel_body(b, &entry))?;
        let id = entry.id;
        self.channels.push(entry);
        self.message_counts.push(0);
        self.message_indexes.push(Vec::new());
        Ok(id)
    }

    /// Writes a metadata record `name` (outside chunks: any open chunk is written first).
    pub fn write_metadata(
        &mut self,
        name: &str,
        metadata: &BTreeMap<String, String>,
    ) -> io::Result<()> {
        self.flush_chunk()?;
        let (offset, length) = self.record(op::METADATA, |b| {
            b.string(name);
            b.string_map(metadata);
        })?;
        self.metadata.push((offset, length, name.to_string()));
        Ok(())
    }

    /// Writes an attachment record with its CRC (outside chunks: any open chunk is written
    /// first). Times in ns.
    pub fn attach(
        &mut self,
        name: &str,
        media_type: &str,
        log_time: u64,
        create_time: u64,
        data: &[u8],
    ) -> io::Result<()> {
        self.flush_chunk()?;
        let (offset, length) = self.record(op::ATTACHMENT, |b| {
            b.u64(log_time);
            b.u64(create_time);
            b.string(name);
            b.string(media_type);
            b.u64(data.len() as u64);
            b.extend_from_slice(data);
            // CRC of all the preceding fields of the body.
            let crc = crc32fast::hash(&b[9..]);
            b.u32(crc);
        })?;
        self.attachments.push(AttachmentEntry {
            offset,
            length,
            log_time,
            create_time,
            data_size: data.len() as u64,
            name: name.to_string(),
            media_type: media_type.to_string(),
        });
        Ok(())
    }

    /// Appends one message to the open chunk (allocation-free once the chunk buffer and the
    /// message indexes have grown to a chunk's size); writes the chunk when it is full.
    pub fn write_message(
        &mut self,
        channel_id: u16,
        sequence: u32,
        log_time: u64,
        publish_time: u64,
        payload: &[u8],
    ) -> io::Result<()> {
        let index = usize::from(channel_id).wrapping_sub(1);
        if index >= self.channels.len() {
            return Err(io::Error::other(format!(
                "unknown MCAP channel {channel_id}"
            )));
        }
        let offset = self.chunk.len() as u64;
        let chunk = &mut self.chunk;
        chunk.push(op::MESSAGE);
        chunk.u64((MESSAGE_HEADER_LEN - 9 + payload.len()) as u64);
        chunk.u16(channel_id);
        chunk.u32(sequence);
        chunk.u64(log_time);
        chunk.u64(publish_time);
        chunk.extend_from_slice(payload);
        self.message_indexes[index].push((log_time, offset));
        self.message_counts[index] += 1;
        self.chunk_times = Some(span(self.chunk_times, log_time));
        self.message_times = Some(span(self.message_times, log_time));
        if self.chunk.len() >= self.chunk_size {
            self.flush_chunk()?;
        }
        Ok(())
    }

    /// Writes the open chunk, if any, and its message index records.
    fn flush_chunk(&mut self) -> io::Result<()> {
        let Some((start_time, end_time)) = self.chunk_times.take() else {
            return Ok(());
        };
        let uncompressed_crc = crc32fast::hash(&self.chunk);
        self.compressed.clear();
        self.compressed
            .reserve(zstd::zstd_safe::compress_bound(self.chunk.len()));
        self.compressor
            .compress_to_buffer(&self.chunk[..], &mut self.compressed)?;
        let compression = "zstd";
        let body_len = 8 + 8 + 8 + 4 + 4 + compression.len() + 8 + self.compressed.len();
        let mut head = std::mem::take(&mut self.scratch);
        head.clear();
        head.push(op::CHUNK);
        head.u64(body_len as u64);
        head.u64(start_time);
        head.u64(end_time);
        head.u64(self.chunk.len() as u64);
        head.u32(uncompressed_crc);
        head.string(compression);
        head.u64(self.compressed.len() as u64);
        let offset = self.position;
        let written = self.emit(&head);
        self.scratch = head;
        written?;
        let compressed = std::mem::take(&mut self.compressed);
        let written = self.emit(&compressed);
        self.compressed = compressed;
        written?;
        let length = self.position - offset;
        // Message index records, one per channel with messages in this chunk.
        let index_start = self.position;
        let mut message_index_offsets = Vec::with_capacity(self.channels.len());
        for i in 0..self.message_indexes.len() {
            if self.message_indexes[i].is_empty() {
                continue;
            }
            let id = self.channels[i].id;
            let entries = std::mem::take(&mut self.message_indexes[i]);
            let (at, _) = self.record(op::MESSAGE_INDEX, |b| {
                b.u16(id);
                b.u32((entries.len() * 16) as u32);
                for &(time, offset) in &entries {
                    b.u64(time);
                    b.u64(offset);
                }
            })?;
            message_index_offsets.push((id, at));
            self.message_indexes[i] = entries;
            self.message_indexes[i].clear();
        }
        self.chunks.push(ChunkEntry {
            start_time,
            end_time,
            offset,
            length,
            message_index_offsets,
            message_index_length: self.position - index_start,
            compressed_size: self.compressed.len() as u64,
            uncompressed_size: self.chunk.len() as u64,
        });
        self.chunk.clear();
        Ok(())
    }

    /// Writes the last chunk, the data end record, the summary section (schemas, channels,
    /// statistics, chunk, attachment and metadata indexes, summary offsets) and the footer;
    /// flushes and returns the output.
    pub fn finish(mut self) -> io::Result<W> {
        self.flush_chunk()?;
        let data_crc = std::mem::take(&mut self.crc).finalize();
        self.record(op::DATA_END, |b| b.u32(data_crc))?;
        // Summary section: its CRC starts here.
        self.crc = crc32fast::Hasher::new();
        let summary_start = self.position;
        let mut groups: Vec<(u8, u64, u64)> = Vec::new();
        let schemas = std::mem::take(&mut self.schemas);
        let channels = std::mem::take(&mut self.channels);
        let chunks = std::mem::take(&mut self.chunks);
        let attachments = std::mem::take(&mut self.attachments);
        let metadata = std::mem::take(&mut self.metadata);

        self.group(op::SCHEMA, &schemas, &mut groups, schema_body)?;
        self.group(op::CHANNEL, &channels, &mut groups, channel_body)?;
        let (first, last) = self.message_times.unwrap_or((0, 0));
        let counts: Vec<(u16, u64)> = channels
            .iter()
            .zip(&self.message_counts)
            .map(|(c, &n)| (c.id, n))
            .collect();
        let total: u64 = self.message_counts.iter().sum();
        let statistics = [(schemas.len(), channels.len(), counts)];
        self.group(
            op::STATISTICS,
            &statistics,
            &mut groups,
            |b, (s, c, counts)| {
                b.u64(total);
                b.u16(*s as u16);
                b.u32(*c as u32);
                b.u32(attachments.len() as u32);
                b.u32(metadata.len() as u32);
                b.u32(chunks.len() as u32);
                b.u64(first);
                b.u64(last);
                b.id_map(counts);
            },
        )?;
        self.group(op::CHUNK_INDEX, &chunks, &mut groups, |b, c| {
            b.u64(c.start_time);
            b.u64(c.end_time);
            b.u64(c.offset);
            b.u64(c.length);
            b.id_map(&c.message_index_offsets);
            b.u64(c.message_index_length);
            b.string("zstd");
            b.u64(c.compressed_size);
            b.u64(c.uncompressed_size);
        })?;
        self.group(op::ATTACHMENT_INDEX, &attachments, &mut groups, |b, a| {
            b.u64(a.offset);
            b.u64(a.length);
            b.u64(a.log_time);
            b.u64(a.create_time);
            b.u64(a.data_size);
            b.string(&a.name);
            b.string(&a.media_type);
        })?;
        self.group(
            op::METADATA_INDEX,
            &metadata,
            &mut groups,
            |b, (offset, length, name)| {
                b.u64(*offset);
                b.u64(*length);
                b.string(name);
            },
        )?;

        let summary_offset_start = self.position;
        for &(opcode, start, length) in &groups {
            self.record(op::SUMMARY_OFFSET, |b| {
                b.push(opcode);
                b.u64(start);
                b.u64(length);
            })?;
        }
        // Footer: the summary CRC covers the summary section and the footer up to this field.
        let mut footer = Vec::with_capacity(29);
        footer.push(op::FOOTER);
        footer.u64(20);
        footer.u64(summary_start);
        footer.u64(summary_offset_start);
        self.emit(&footer)?;
        let summary_crc = std::mem::take(&mut self.crc).finalize();
        self.emit(&summary_crc.to_le_bytes())?;
        self.emit(MAGIC)?;
        self.out.flush()?;
        Ok(self.out)
    }
}

/// `(min, max)` of `range` and `t`.
fn span(range: Option<(u64, u64)>, t: u64) -> (u64, u64) {
    match range {
        None => (t, t),
        Some((a, b)) => (a.min(t), b.max(t)),
    }
}

fn schema_body(b: &mut Vec<u8>, s: &SchemaEntry) {
    b.u16(s.id);
    b.string(&s.name);
    b.string(&s.encoding);
    b.u32(s.data.len() as u32);
    b.extend_from_slice(&s.data);
}

fn channel_body(b: &mut Vec<u8>, c: &ChannelEntry) {
    b.u16(c.id);
    b.u16(c.schema_id);
    b.string(&c.topic);
    b.string(&c.message_encoding);
    // No channel metadata: an empty map.
    b.u32(0);
}
