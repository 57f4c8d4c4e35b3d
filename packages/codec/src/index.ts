/**
 * @vizstream/codec — wire formats and codecs for streaming molecular structures, trajectory
 * frames, meshes and volume bricks. Byte layouts: docs/wire-format.md.
 */
export { CodecError, type CodecErrorCode } from './errors.ts';
export { interleaveAxes, type InterleavedPositions } from './interleave.ts';
export {
  quantizePositions,
  quantizeInterleaved,
  dequantizePositions,
  quantizationStep,
  quantizationError,
  float32ErrorBound,
  boundingBox,
  U16_LEVELS,
  type Vec3,
} from './quantize.ts';
export {
  codecs,
  quantizeU16,
  temporalDelta,
  decodeDeltaVarint,
  zigzagVarint,
  snappy,
  colorRGB8,
  colorPack,
  octNormal,
  normalXY,
  packRGB,
  unpackRGB,
  boxForErrorBound,
  CodecId,
  type Codec,
  type BoxParams,
  type DeltaParams,
  type CountParams,
  type LengthParams,
} from './codecs.ts';
export { type PackOptions, setDecodeBackend, resolveDecodeBackend } from './frame2-pack.ts';
export { type DecodeBackend } from './frame2-wasm.ts';
export { base64Bytes, lazyKernel } from './wasm-instance.ts';
export { type PredictorName } from './predict.ts';
export { ensureSnappy, setSnappy, getSnappy, type SnappyCodec } from './snappy.ts';
export { encodeVolumeHead, decodeVolumeHead, VOLUME_HEAD_VERSION, type VolumeHead } from './volume-head.ts';
export { peekHeader, MessageKind, type MessageHeader, type MessageKindName } from './bytes.ts';
export {
  encodeMolecule,
  decodeMolecule,
  MOLECULE_FORMAT,
  MOLECULE_VERSION,
  type MoleculeMessage,
  type MoleculeGroup,
  type MoleculeGrid,
} from './molecule-message.ts';
export {
  encodeAtomTable,
  decodeAtomTable,
  encodeFrame1,
  encodeFrame2,
  decodeFrame,
  decodeFrameAsync,
  FrameEncoder,
  FrameDecoder,
  frameError,
  thesisBox,
  ATOMS_FORMAT,
  ATOMS_VERSION,
  FRAME_VERSION,
  type AtomTable,
  type Frame1,
  type Frame2,
  type FrameMessage,
  type EncodeFrameOptions,
  type DecodeFrameOptions,
  type FrameEncoderOptions,
  type FramePack,
  type ThesisFrameInput,
  type ThesisMesh,
} from './frame.ts';
export {
  encodeMesh,
  decodeMesh,
  meshAttributes,
  MESH_FORMAT,
  MESH_VERSION,
  MESH_VERTEX_STRIDE,
  MESH_VERTEX_LAYOUT,
  MeshMode,
  type MeshInput,
  type MeshMessage,
} from './mesh.ts';
export {
  encodeBrick1,
  encodeBrick2,
  decodeBrick,
  decodeBrickAsync,
  brickDataType,
  BRICK_VERSION,
  type Brick1,
  type Brick2,
  type BrickMessage,
  type BrickData,
  type BrickDataType,
  type EncodeBrick2Input,
} from './brick.ts';
