#pragma once
// `thermosed bench render`: frames per second of the headless renderer at 1280x720 on
// a synthetic scene (512x512 temperature field, 500 discs with 200-point trajectories),
// drawn through OSMesa exactly as a run draws its frames. Prints a table, or one JSON
// object with `json`. Returns the exit status (1 when no context can be made).
namespace thermosed {

int benchRender(bool json);

}  // namespace thermosed
