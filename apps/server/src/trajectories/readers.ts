/** The trajectory readers (packages/structure/src/trajectory) that the server uses, in one place. */
export {
  openTrajectory,
  trajectoryFormatFromName,
  TrajectoryError,
  type ByteSource,
  type TrajectoryFormat,
  type TrajectoryFrame,
  type TrajectoryReader,
} from '@vizstream/structure';
