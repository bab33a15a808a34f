name: /etc
