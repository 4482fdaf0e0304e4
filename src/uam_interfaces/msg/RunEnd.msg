# How the run ended (topic uam/run_end), published once by the plant with the state that ends
# it; header.stamp is that state's time. The statuses: uam_sim.termination.ExitStatus.
std_msgs/Header header
string status                # completed | diverged | singular
string reason                # why, in one line
