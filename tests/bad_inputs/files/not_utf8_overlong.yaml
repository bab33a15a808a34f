name: overlong
# À¯
