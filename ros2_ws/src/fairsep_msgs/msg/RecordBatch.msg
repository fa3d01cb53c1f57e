# Per-step messages a node published, handed to the recorder in one delivery
# (/fairsep/record/batch): the recorder writes each entry into the bag under its own topic,
# with these log and publish times and exactly these CDR bytes. Published every few tens of
# milliseconds by the node that owns the topics (simulator: state, disturbance, /clock;
# controller: command, status); the per-step topics themselves are still published on DDS.

uint64 sequence                 # this publisher's batch number: 1, 2, ... (a gap: batches lost)
string[] topics                 # the topics of this batch's entries
uint64[] topic_first            # per topic: messages of it this publisher put in earlier batches
                                # (including those published while no recorder listened)
uint16[] topic_index            # per entry: its topic (index into topics)
int64[] log_time_ns             # per entry: log time, the sim time of the step it belongs to [ns]
int64[] publish_time_ns         # per entry: the publisher's system clock at publication [ns]
uint32[] size                   # per entry: length of its CDR bytes in data [bytes]
uint8[] data                    # the entries' CDR bytes (encapsulation header included), in order
bool awaited                    # the publisher waits, or soon will, for the recorder's progress
                                # past this batch (flow control, the end of a run): write it to the
                                # file at once
