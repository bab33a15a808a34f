name: ctl
