# One acoustic two-way-travel-time range (or the report that a ping got no reply).
std_msgs/Header header          # stamp: when the measurement was delivered to the receiver
string source                   # the vehicle or beacon that pinged (e.g. "uuv2", "lbl1")
string receiver                 # the vehicle that received the report (e.g. "uuv1")
time ping_time                  # when the ping was emitted
time reply_time                 # when the echo was heard by the source (ping_time + 2 R / c)
geometry_msgs/Point source_position  # [m] ENU position of the source at ping time (`map`)
bool detected                   # false: the ping was lost (no echo above threshold)
bool false_alarm                # simulator truth for analysis: the echo was not the target
float64 range_m                 # [m] measured range source -> target (valid if detected)
float64 sigma_m                 # [m] 1-sigma range noise
float64 snr_db                  # [dB] two-way (active) SNR of the echo
