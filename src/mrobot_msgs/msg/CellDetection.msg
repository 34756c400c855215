# Outcome of one sensor look at one search cell (thesis ch. 4 binary search channel).
std_msgs/Header header          # stamp: time of the look; frame_id: `map`
string vehicle                  # the UUV that looked
uint32 cell_index               # row-major index iy * nx + ix into the search grid
uint32 ix                       # cell column (x, east) index
uint32 iy                       # cell row (y, north) index
bool detected                   # the detector's binary decision d in {0, 1}
uint32 pass_count               # n: how many times this cell has been looked at, this one included
float64 p_d                     # detection probability of the operating point used [0, 1]
float64 p_f                     # false-alarm probability of the operating point used [0, 1]
float64 snr                     # linear SNR of the cell
