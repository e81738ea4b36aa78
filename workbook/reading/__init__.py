"""Reading untrusted files: archive checks, the streaming cell reader, a submission's saved values."""
